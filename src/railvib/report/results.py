"""Reports of results: a run (``results.nc``), a sweep (``railvib sweep`` output) or a study
(``railvib study`` output).

:func:`results_report` reads the results, recognises their kind (``KINDS``, in order:
``study`` — results carrying ``study_json``, :mod:`railvib.report.study`; ``run`` — a Dataset
over ``time`` with ``wheel_position``; ``sweep`` — a summary over ``speed`` with
``max_deck_acceleration``) and builds a :class:`~railvib.report.page.Page`; the page,
template and rendering are shared.
"""

from __future__ import annotations

import json
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING

from ..errors import RailvibError
from .figures import file_data_uri, png_data_uri
from .page import OPEN, Cell, Figure, Page, Section, Table, Verdict, html
from .scenario_echo import scenario_rows

if TYPE_CHECKING:
    import xarray as xr

    from ..scenario import Scenario

PROVENANCE = ("railvib_version", "library_versions", "created", "scenario_sha256", "seed",
              "solver_method", "hht_alpha", "time_step", "n_steps", "n_modes")  # fmt: skip


def _scenario(ds: xr.Dataset) -> Scenario:
    from ..io import scenario_from_text

    text = ds.attrs.get("scenario_json")
    if not text:
        raise RailvibError("the results carry no scenario (attribute scenario_json); they were "
                           "not written by railvib run or railvib sweep")  # fmt: skip
    return scenario_from_text(text, "the results' scenario_json")


def _check_table(rows, caption: str = "checks") -> Table:
    return Table.of(["where", "check", "value", "limit", "unit", "utilisation", "result",
                     "clause"],
                    [[where, c.name, c.value, c.limit, c.unit, c.utilisation, bool(c.passed),
                      c.clause] for where, c in rows], caption=caption, id="checks")  # fmt: skip


def _verdict(checks) -> Verdict:
    failed = [f"{where}: {c.name}" for where, c in checks if not c.passed]
    if not checks:
        return Verdict("no checks apply to these results", OPEN)
    if failed:
        return Verdict(f"{len(failed)} of {len(checks)} checks FAIL: " + "; ".join(failed),
                       "fail")  # fmt: skip
    return Verdict(f"all {len(checks)} checks pass", "pass")


def _figure_6_9(scenario: Scenario, line_speed: float | None = None) -> Section:
    from ..post.dynamic_analysis import scenario_dynamic_analysis

    section = Section("Is a dynamic analysis required? (EN 1991-2 Figure 6.9)")
    try:
        result = scenario_dynamic_analysis(scenario, line_speed)
    except RailvibError as error:
        section.paragraphs.append(f"Figure 6.9 cannot be walked: {error}")
        return section
    section.tables.append(Table.of(
        ["question", "answer", "why", "clause"],
        [[s.question, "yes" if s.answer else "no", s.reason, s.clause] for s in result.steps],
        id="figure-6-9"))  # fmt: skip
    css = OPEN if result.required is None else ("fail" if result.required else "pass")
    section.paragraphs.append(f"V = {(line_speed or scenario.speed) * 3.6:.4g} km/h, "
                              f"branch: {result.branch}.")  # fmt: skip
    section.tables.append(Table(["outcome"], [[Cell(f"→ {result.outcome}", css)]]))
    return section


def _bridge_section(scenario: Scenario) -> Section:
    from ..modes import bridge_modes
    from ..post.passage_plots import mode_shapes

    section = Section("Model")
    bridge = scenario.bridge
    if bridge is None:
        section.paragraphs.append("No bridge: the vehicles run on rigid track.")
    else:
        modes = bridge_modes(bridge)
        section.tables.append(Table.of(
            ["mode", "frequency (Hz)", "damping ratio", "label"],
            [[k + 1, float(modes.frequencies[k]), float(modes.damping_ratios[k]),
              modes.labels[k]] for k in range(len(modes))],
            caption=f"bridge: {bridge.type}, retained modes", id="bridge-modes"))  # fmt: skip
        section.figures.append(Figure(png_data_uri(mode_shapes(bridge)),
                                      f"{bridge.type}: the first mode shapes", "mode_shapes"))
    if scenario.track is not None:
        section.paragraphs.append(f"Track: {scenario.track.type}.")
    return section


def _vehicle_tables(scenario: Scenario) -> list[Table]:
    from ..modes import vehicle_modes

    kinds: dict[str, int] = {}
    for vehicle in scenario.train:
        kinds[vehicle.type] = kinds.get(vehicle.type, 0) + 1
    tables = [Table.of(["vehicle type", "count"], list(kinds.items()), caption="train")]
    seen = set()
    for k, vehicle in enumerate(scenario.train):
        key = vehicle.model_dump_json(exclude={"position"})
        if key in seen:
            continue
        seen.add(key)
        modes = vehicle_modes(vehicle)
        if not len(modes):
            continue
        tables.append(Table.of(
            ["mode", "frequency (Hz)", "damping ratio", "label", "dominant DOF"],
            [[j + 1, float(modes.frequencies[j]), float(modes.damping_ratios[j]),
              modes.labels[j], modes.dominant_dofs[j]] for j in range(len(modes))],
            caption=f"train[{k}] {vehicle.type}: modes on rigid track, DOFs "
                    f"{', '.join(modes.dof_names)}"))  # fmt: skip
    return tables


def _scenario_section(scenario: Scenario) -> Section:
    rows = scenario_rows(scenario)
    train = [r for r in rows if r[0].startswith("train[")]
    other = [r for r in rows if not r[0].startswith("train[")]
    return Section("Scenario (resolved, SI units)", [f"scenario digest {scenario.digest()}"], [
        Table.of(["field", "value", "unit"], other, id="scenario"),
        Table.of(["field", "value", "unit"], train, caption="train", collapsed=len(train) > 30),
    ])  # fmt: skip


def _provenance(attrs: dict, extra: dict | None = None) -> Section:
    rows = [[key, str(attrs[key])] for key in PROVENANCE if key in attrs]
    rows += [[key, str(value)] for key, value in (extra or {}).items()]
    return Section("Provenance", tables=[Table.of(["attribute", "value"], rows, id="provenance")])


def _run_sections(ds: xr.Dataset, *, animation: bool = True, frames: int = 30,
                  track: str = "ballasted") -> Page:  # fmt: skip
    import tempfile

    from ..channels import PLOT_CHANNELS, has
    from ..errors import ModelError
    from ..post import run_table
    from ..post.assessment import bridge_checks
    from ..post.passage_plots import (
        deck_response_map,
        rail_deflection_along_track,
        save_passage_animation,
    )
    from ..post.plotting import (
        midspan_acceleration,
        midspan_deflection,
        run_title,
        vehicle_acceleration,
    )
    from ..post.run_checks import run_checks

    scenario = _scenario(ds)
    checks = run_checks(ds, track) + [("bridge", c) for c in bridge_checks(scenario)]
    table = run_table(ds)
    summary = Section("Checks", [f"{run_title(ds)}; {ds.sizes['time']} steps over "
                                 f"{float(ds.time[-1]):.4g} s; {track.replace('_', ' ')} track"],
                      [_check_table(checks)])  # fmt: skip
    if "energy_residual" in ds.attrs:  # railvib.post.energy
        residual, scale = 100 * ds.attrs["energy_residual"], ds.attrs["energy_scale"]
        summary.paragraphs.append(f"Energy balance: residual {residual:.2g} % of the energy "
                                  f"scale ({scale:.3g} J).")  # fmt: skip
    rows = list(table.itertuples(index=False))
    contact = [r for r in rows if "contact force" in r.quantity]
    columns = ["quantity", "location", "value", "unit"]
    maxima = Section("Maxima", tables=[
        Table.of(columns, [r for r in rows if r not in contact], id="maxima"),
        Table.of(columns, contact, caption="contact forces", collapsed=len(contact) > 12)])
    model = _bridge_section(scenario)
    model.tables += _vehicle_tables(scenario)
    plots = Section("Plots")
    makers = []
    if ds.sizes.get("station"):
        makers += [(midspan_deflection, "deflection at midspans", "midspan_deflection"),
                   (midspan_acceleration, "deck acceleration at midspans (EN 1990 A2 cut-off)",
                    "midspan_acceleration")]  # fmt: skip
        if has(ds, "bridge_displacement", "wheel_position"):
            makers.append((deck_response_map, "x–t map of the deck deflection at the recorded "
                           "stations", "deck_response_map"))  # fmt: skip
    if ds.sizes.get("vehicle_dof"):
        makers.append((vehicle_acceleration, "vehicle accelerations", "vehicle_acceleration"))
    makers = [m for m in makers if has(ds, *PLOT_CHANNELS.get(m[2], ()))]
    if "rail_displacement" in ds and ds.sizes.get("rail_station", 0) >= 2:
        times = ds.time.values[[len(ds.time) // 4, len(ds.time) // 2, 3 * len(ds.time) // 4]]
        makers.append((lambda d: rail_deflection_along_track(d, times),
                       "rail deflection along the track", "rail_deflection"))  # fmt: skip
    for make, caption, name in makers:
        plots.figures.append(Figure(png_data_uri(make(ds)), caption, name))
    if animation:
        with tempfile.TemporaryDirectory() as folder:
            try:
                path = save_passage_animation(ds, Path(folder) / "passage.gif", frames=frames)
            except (KeyError, ModelError) as why:
                text = why.args[0] if isinstance(why, KeyError) else "; ".join(why.problems)
                plots.paragraphs.append(f"No animation: {text}.")
            else:
                plots.figures.append(Figure(file_data_uri(path), "animation of the passage "
                                            "(deflection with the axles)", "passage"))  # fmt: skip
    sections = [summary, _figure_6_9(scenario) if scenario.bridge else None, maxima, model,
                plots, _scenario_section(scenario), _provenance(ds.attrs)]  # fmt: skip
    return Page(f"railvib run report: {scenario.name}", run_title(ds),
                [s for s in sections if s is not None], _verdict(checks))  # fmt: skip


def _sweep_sections(summary: xr.Dataset, *, directory: Path | None = None,
                    track: str = "ballasted", **_) -> Page:  # fmt: skip
    from ..post.assessment import bridge_checks, sweep_assessment, train_resonance_speeds
    from ..post.eurocode import CheckResult
    from ..post.plotting import speed_envelope

    scenario = _scenario(summary)
    assessment = sweep_assessment(summary, track=track)
    checks = [(f"{row.train}, span {row.span}", CheckResult(
        f"peak deck acceleration at {row.critical_speed_km_h:.4g} km/h",
        row.max_deck_acceleration_m_s2, row.limit_m_s2, "m/s^2", row.utilisation,
        bool(row.passed), row.clause))
        for row in assessment.itertuples(index=False)]  # fmt: skip
    checks += [("bridge", c) for c in bridge_checks(scenario)]
    speeds = summary.speed.values * 3.6
    trains = [str(t) for t in summary.train.values] if "train" in summary.dims else []
    overview = Section("Checks", [
        f"{len(trains) or 1} train(s) × {speeds.size} speeds, {speeds.min():.4g}–"
        f"{speeds.max():.4g} km/h" + (f": {', '.join(trains)}" if trains else "")],
        [_check_table(checks), Table.of(list(assessment.columns),
                                        assessment.itertuples(index=False),
                                        caption="worst case per train and span",
                                        id="assessment")])  # fmt: skip
    worst = assessment.loc[assessment.utilisation.idxmax()]
    resonances = None
    if trains:
        try:
            resonances = train_resonance_speeds(scenario, worst.train)
        except RailvibError:
            resonances = None  # a train without a regular interval D
    plots = Section("Plots", figures=[
        Figure(png_data_uri(speed_envelope(
            summary, "max_deck_acceleration", ylabel="peak deck acceleration (m/s²)",
            limit=float(worst.limit_m_s2), resonances=resonances,
            resonance_train=worst.train if trains else None,
            limit_label=f"limit {worst.limit_m_s2:g} m/s² (EN 1990 A2.4.4.2.1)",
            title="Peak deck acceleration")), "peak deck acceleration against speed",
            "envelope_deck_acceleration"),
        Figure(png_data_uri(speed_envelope(
            summary, "max_deflection", scale=1e3, ylabel="max deflection (mm, down positive)",
            resonances=resonances, resonance_train=worst.train if trains else None,
            title="Largest deflection")), "largest deflection against speed",
            "envelope_deflection")])  # fmt: skip
    for path in sorted(directory.glob("critical_*.png")) if directory else []:
        plots.figures.append(Figure(file_data_uri(path), f"at the critical speed (railvib sweep's "
                                    f"{path.name})", path.stem))  # fmt: skip
    extra = {"scenario_sha256": scenario.digest()}
    record = directory / "sweep.json" if directory else None
    if record is not None and record.is_file():
        stored = json.loads(record.read_text(encoding="utf-8"))
        extra |= {f"sweep.{k}": json.dumps(v) if not isinstance(v, str) else v
                  for k, v in stored.items()}  # fmt: skip
    sections = [overview, _figure_6_9(scenario, float(summary.speed.max())), plots,
                _bridge_section(scenario), _scenario_section(scenario),
                _provenance(summary.attrs, extra)]  # fmt: skip
    return Page(f"railvib sweep report: {scenario.name}",
                f"{len(trains) or 1} train(s), {speeds.min():.4g}–{speeds.max():.4g} km/h",
                sections, _verdict(checks))  # fmt: skip


def _study_sections(ds: xr.Dataset, **options) -> Page:
    from .study import study_sections

    return study_sections(ds, **options)


KINDS: dict[str, tuple[Callable[[xr.Dataset], bool], Callable[..., Page]]] = {
    "study": (lambda ds: "study_json" in ds.attrs, _study_sections),
    "run": (lambda ds: "time" in ds.dims and ("wheel_position" in ds or "decimate" in ds.attrs),
            _run_sections),
    "sweep": (lambda ds: "speed" in ds.dims and "max_deck_acceleration" in ds, _sweep_sections),
}


def _load(source) -> tuple[xr.Dataset, Path | None]:
    import xarray as xr

    from ..io import read_results

    if isinstance(source, xr.Dataset):
        return source, None
    path = Path(source)
    if path.is_dir():
        for name in ("sweep.nc", "results.nc"):
            if (path / name).is_file():
                return read_results(path / name), path
        raise RailvibError(f"{path}: no sweep.nc or results.nc in this directory")
    if not path.is_file():
        raise RailvibError(f"{path}: no such results file or directory")
    return read_results(path), path.parent


def results_report(source, **options) -> Page:
    """The report page of a run, sweep or study (a Dataset, a ``.nc`` file or a ``railvib run``
    / ``sweep`` / ``study`` directory). Options: ``track`` (ballasted / direct_fastening),
    ``animation`` (runs: embed a GIF of the passage), ``frames``."""
    ds, directory = _load(source)
    for kind, (recognise, build) in KINDS.items():
        if recognise(ds):
            if kind == "sweep":
                options = options | {"directory": directory}
            return build(ds, **options)
    raise RailvibError(f"{source}: not results of railvib run, sweep or study (kinds: "
                       f"{', '.join(KINDS)})")  # fmt: skip


def write_results_report(source, out: str | Path, **options) -> Path:
    """Write :func:`results_report` as one self-contained HTML file ``out``."""
    out = Path(out)
    page = results_report(source, **options)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(html(page), encoding="utf-8")
    return out
