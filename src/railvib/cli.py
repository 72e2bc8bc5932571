"""Command line: a thin typer app over the Python API (no logic of its own)."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Annotated

import typer
from rich.markup import escape

from .cli_models import bridge_app, vehicle_app
from .cli_output import _console, _fail, _first_run_status, _print_table, _show_warnings

# plain (click) help: the rich help formatter alone costs ~0.15 s of start-up (issue 11)
app = typer.Typer(help="railvib: railway vehicle–track–bridge dynamics.", no_args_is_help=True,
                  rich_markup_mode=None)

app.add_typer(vehicle_app, name="vehicle")
app.add_typer(bridge_app, name="bridge")

MAX_MEMORY_HELP = (
    "Memory a run may use, e.g. '4 GB' (sets solver.max_memory; default: the scenario's)."
)


def _version(value: bool) -> None:
    if value:
        from . import __version__

        _console().print(f"railvib {__version__}")
        raise typer.Exit()


@app.callback()
def main(
    version: Annotated[
        bool, typer.Option("--version", callback=_version, is_eager=True, help="Show the version.")
    ] = False,
) -> None:
    """railvib: railway vehicle–track–bridge dynamics."""
    _show_warnings()


@app.command()
def run(
    scenario: Annotated[
        Path | None, typer.Argument(help="Scenario file (YAML/JSON); none: the built-in default.")
    ] = None,
    out: Annotated[Path, typer.Option("--out", help="Output directory.")] = Path("railvib_out"),
    max_memory: Annotated[str | None, typer.Option("--max-memory", help=MAX_MEMORY_HELP)] = None,
) -> None:
    """Simulate a scenario; print a summary; write results.nc, summary.csv and plots to OUT.

    The results stream into OUT/results.nc as the run goes (output.channels and
    output.decimate of the scenario choose what is recorded)."""
    from .io import check_output_dir, default_scenario, load_scenario, write_table
    from .post import run_table
    from .post.plotting import save_standard_plots
    from .simulate import simulate
    from .studies.fields import with_field

    console = _console()
    try:
        model = default_scenario() if scenario is None else load_scenario(scenario)
        check_output_dir(out)  # before the run: a typo in --out must not lose it
        if max_memory is not None:
            model = with_field(model, "solver.max_memory", max_memory)
        console.print(f"running [bold]{escape(model.name)}[/] …")
        try:
            out.mkdir(parents=True, exist_ok=True)
            with _first_run_status():
                ds = simulate(model, path=out / "results.nc")
        except OSError as error:
            raise OSError(f"cannot write results to --out {str(out)!r}: "
                          f"{error.strerror or error}") from error  # fmt: skip
    except Exception as error:  # noqa: BLE001 - no foreign exception reaches a user
        _fail(error)
    table = run_table(ds)
    rows, previous = [], None
    for row in table.itertuples(index=False):  # a quantity repeated on the next row: once
        shown = "" if row.quantity == previous else escape(row.quantity)
        rows.append([shown, escape(row.location), f"{row.value:.5g}", escape(row.unit)])
        previous = row.quantity
    _print_table(console, f"{model.name}: summary", ["quantity", "location", "value", "unit"],
                 rows, numbers=("value",), fold=True)  # fmt: skip
    try:
        write_table(table, out / "summary.csv")
        plots = save_standard_plots(ds, out)
    except OSError as error:
        _fail(OSError(f"cannot write results to --out {str(out)!r}: {error.strerror or error}"))
    written = [out / "results.nc", out / "summary.csv"]
    console.print(escape(f"wrote {', '.join(map(str, written))}, "
                         + ", ".join(p.name for p in plots)))  # fmt: skip


VARY_HELP = (
    "NAME=START:STOP:STEP[UNIT] or NAME=V1,V2,... (repeatable). A unit goes on every value "
    "(200km/h,70m/s) or once at the end, for all of them: speed=200,250km/h is 200 and "
    "250 km/h; speed=100:400:5km/h is 100 to 400 km/h in steps of 5 km/h."
)


@app.command()
def sweep(
    scenario: Annotated[Path, typer.Argument(help="Scenario file (YAML/JSON).")],
    vary: Annotated[list[str] | None, typer.Option("--vary", help=VARY_HELP)] = None,
    train: Annotated[
        str | None, typer.Option("--train", help="Catalogue trains: HSLM-A1..A10 or A,B.")
    ] = None,
    out: Annotated[Path, typer.Option("--out", help="Output directory.")] = Path("railvib_sweep"),
    executor: Annotated[
        str, typer.Option(help="auto (batched speeds of each case side by side on threads, "
                          "the rest serial), serial, threads (also non-batchable speeds) "
                          "or process (cases or non-batchable speeds).")
    ] = "auto",
    workers: Annotated[int | None, typer.Option(help="Threads or processes (default: the CPU "
                                                     "count).")] = None,
    track: Annotated[
        str, typer.Option(help="ballasted or direct_fastening (EN 1990 A2).")
    ] = "ballasted",
    resume: Annotated[bool, typer.Option("--resume", help="Reuse finished cases in OUT.")] = False,
    max_memory: Annotated[str | None, typer.Option("--max-memory", help=MAX_MEMORY_HELP)] = None,
    plots: Annotated[
        bool, typer.Option("--plots/--no-plots", help="Envelope plots and a run at the critical "
                           "speed with its plots (--no-plots: the tables and sweep.nc only).")
    ] = True,
) -> None:
    """Run every train at every value of the varied fields; write sweep.nc, summary.csv, plots.

    Deck accelerations are checked by EN 1990 A2.4.4.2.1: the bridge must keep three modes."""
    from rich.progress import Progress

    from ._kernels import cache_is_cold
    from .compile import compile_kernels
    from .io import check_output_dir, load_scenario, sweep_files
    from .post.assessment import bridge_checks, sweep_assessment, train_resonance_speeds
    from .simulate import simulate
    from .studies import cases, expand_trains, parse_vary
    from .studies import sweep as run_sweep
    from .studies.fields import with_field, with_train
    from .studies.sweep import check_en1990_cutoff

    console = _console()
    store = grid = None
    try:
        model = load_scenario(scenario)
        check_output_dir(out)  # before any case runs: a typo in --out must not lose the sweep
        varied = dict(parse_vary(spec) for spec in vary or [])
        trains = expand_trains(train) if train else None
        grid = cases(model, varied, trains)
        check_en1990_cutoff(model, varied, trains)
        # the store keys resuming on the scenario as given: --max-memory changes no result
        store = sweep_files(out, model, varied, trains, resume=resume)
        if max_memory is not None:
            model = with_field(model, "solver.max_memory", max_memory)
        speeds = len(varied.get("speed", [model.speed]))
        console.print(escape(f"{len(grid)} case(s) × {speeds} speed(s) → {out}"))
        if resume:
            console.print(
                f"resumed: {len(store.done)} of {len(grid)} cases already done"
                + ("" if store.resumed else escape(f" (no earlier sweep in {out})"))
            )
        if cache_is_cold():  # compile before the progress bar shows
            with _first_run_status():
                compile_kernels()
        with Progress(console=console, transient=True) as progress:
            task = progress.add_task("sweeping", total=len(grid), completed=len(store.done))

            def finished(case, result):
                store.save(case, result)
                progress.advance(task)

            summary = run_sweep(model, varied, trains=trains, executor=executor, workers=workers,
                                cutoff_frequency="en1990", on_case=finished,
                                done=store.done)  # fmt: skip
    except Exception as error:  # noqa: BLE001 - no foreign exception reaches a user
        _fail(error)
    except KeyboardInterrupt:
        saved = (
            f"{len(store.done)} of {len(grid)} cases are saved in {out / 'cases'}; "
            "run the same command with --resume to finish"
            if store
            else "nothing saved"
        )
        _console(stderr=True).print(escape(f"interrupted: {saved}"), highlight=False,
                                    soft_wrap=True)  # fmt: skip
        raise typer.Exit(code=130) from None
    try:
        checks = sweep_assessment(summary, track=track)
        worst = checks.loc[checks.utilisation.idxmax()]
        resonances = train_resonance_speeds(model, worst.train) if trains and plots else None
        critical = model if not trains else with_train(model, worst.train)
        critical_run = simulate(
            critical.model_copy(update={"speed": worst.critical_speed_km_h / 3.6})
        ) if plots else None  # fmt: skip
    except Exception as error:  # noqa: BLE001 - no foreign exception reaches a user
        _fail(error)
    try:
        store.write(summary, checks)
        figures = []
        if plots:
            from .post.plotting import save_standard_plots, save_sweep_plots

            figures = save_sweep_plots(summary, out, limit=checks.limit_m_s2.iloc[0],
                                       resonances=resonances,
                                       resonance_train=worst.train if trains else None)
            figures += save_standard_plots(critical_run, out, prefix="critical_")
    except OSError as error:
        _fail(OSError(f"cannot write the sweep to --out {str(out)!r}: {error.strerror or error}"))
    _print_table(console, "worst case per train (EN 1990 A2.4.4.2.1 peak deck acceleration)",
                 [str(c) for c in checks.columns],
                 [[f"{v:.4g}" if isinstance(v, float) else escape(str(v)) for v in row]
                  for row in checks.itertuples(index=False)],
                 numbers=tuple(str(c) for c in checks.select_dtypes("number").columns))  # fmt: skip
    for check in bridge_checks(model):
        console.print(escape(f"{check.clause}: {check.name}: {check.value:.4g} {check.unit} "
                             f"({'pass' if check.passed else 'outside'})"))  # fmt: skip
    written = [out / "sweep.nc", out / "summary.csv", out / "checks.csv"]
    console.print(escape(f"wrote {', '.join(map(str, written + [f.name for f in figures]))}"))


@app.command()
def study(
    file: Annotated[Path, typer.Argument(help="Study file (YAML/JSON, docs/studies.md).")],
    out: Annotated[Path, typer.Option("--out", help="Output directory.")] = Path("railvib_study"),
    executor: Annotated[str, typer.Option(help="serial, process or dask.")] = "serial",
    scheduler: Annotated[
        str | None, typer.Option(help="Dask scheduler address (else a LocalCluster).")
    ] = None,
    workers: Annotated[int | None, typer.Option(help="Processes or LocalCluster workers.")] = None,
    resume: Annotated[bool, typer.Option("--resume", help="Skip the cases done in OUT.")] = False,
    shard: Annotated[
        str | None, typer.Option(help="I/N: run only shard I of N (0 <= I < N) into OUT.")
    ] = None,
) -> None:
    """Run a study (designs, Monte Carlo, Sobol, Morris); write results.nc, statistics and
    plots to OUT; resumable (--resume) and shardable (--shard) for job arrays."""
    from rich.progress import Progress

    from ._kernels import cache_is_cold
    from .compile import compile_kernels
    from .io import check_output_dir
    from .io.study_files import load_study
    from .studies import StudyStore, run_study
    from .studies.report import study_report
    from .studies.runner import parse_shard, unique_cases

    console = _console()
    store = unique = None
    try:
        model = load_study(file)
        check_output_dir(out)
        parts = parse_shard(shard) if shard else None
        cases = model.cases()
        unique = unique_cases(cases)
        store = StudyStore(out, model, [c.key for c in unique], resume=resume,
                           shard=parts is not None)  # fmt: skip
        console.print(escape(f"{model.name}: {model.design}, {len(cases)} sample(s), "
                             f"{len(unique)} case(s) → {out}"))  # fmt: skip
        if resume or parts:
            console.print(f"resumed: {len(store.done)} of {len(unique)} cases already done"
                          + ("" if store.resumed else escape(f" (none found in {out})")))
        if cache_is_cold():  # compile before the progress bar shows
            with _first_run_status():
                compile_kernels()
        with Progress(console=console, transient=True) as progress:
            task = progress.add_task("running", total=len(unique), completed=len(store.done))
            result = run_study(model, store, executor=executor, workers=workers,
                               scheduler=scheduler, shard=parts, cases=cases,
                               on_outcome=lambda _: progress.advance(task))  # fmt: skip
        console.print(f"ran {result.ran}, skipped {result.skipped}, failed {result.failed} "
                      f"of {result.cases} case(s)")  # fmt: skip
        for key, error in sorted(store.failed.items()):
            console.print(escape(f"failed {key[:12]}: {error} (details in failures/{key}.json)"))
        if result.dataset is None:
            console.print(escape(f"{result.missing} case(s) still to run; run the other shards, "
                                 "then once more with --resume to assemble"))  # fmt: skip
            return
        report = study_report(model, result.dataset)
        written = report.write(out)
    except Exception as error:  # noqa: BLE001 - no foreign exception reaches a user
        _fail(error)
    except KeyboardInterrupt:
        saved = (f"{len(store.done)} of {len(unique)} cases are saved in {out / 'records'}; run "
                 "the same command with --resume to finish" if store else "nothing saved")
        _console(stderr=True).print(escape(f"interrupted: {saved}"), highlight=False,
                                    soft_wrap=True)  # fmt: skip
        raise typer.Exit(code=130) from None
    _print_table(console, f"{model.name}: {report.label}", ["statistic", "value", "low", "high"],
                 [[escape(r.statistic)] + [f"{v:.4g}" if v == v else ""  # NaN: none
                                           for v in (r.value, r.low, r.high)]
                  for r in report.statistics.itertuples()],
                 numbers=("value", "low", "high"))  # fmt: skip
    for e in report.exceedance:
        console.print(escape(f"P({report.label} > {e.limit:g}) = {e.probability:.4g} "
                             f"[{e.low:.4g}, {e.high:.4g}] ({e.confidence:.0%} {e.method}, "
                             f"{e.exceeding} of {e.samples})"))  # fmt: skip
    if report.indices is not None:
        columns = [str(c) for c in report.indices.columns]
        _print_table(console, f"{model.design} indices", columns,
                     [[escape(str(v)) if isinstance(v, str) else f"{v:.3g}" for v in row]
                      for row in report.indices.itertuples(index=False)],
                     numbers=tuple(columns[1:]))  # fmt: skip
    for note in report.notes:
        console.print(escape(f"note: {note}"))
    console.print(escape(f"wrote {', '.join(p.name for p in written)} to {out}"))


@app.command()
def verify(
    report: Annotated[Path | None, typer.Option(
        "--report", help="Also write verification.html and verification.md into this directory.")
    ] = None,
) -> None:
    """Run the built-in verification cases against their references; exit 1 if any fails."""
    from .verification import run_cases

    outcomes = run_cases()
    columns = ["case", "railvib", "reference", "error", "tolerance", "result", "source"]
    rows = [[escape(o.case.name), f"{o.value:.6g}", f"{o.expected:.6g}", f"{o.error:.2e}",
             f"{o.case.tolerance:.0e}", "pass" if o.passed else "[red]FAIL[/]",
             escape(o.case.reference)] for o in outcomes]  # fmt: skip
    _print_table(_console(), "railvib verification", columns, rows,
                 numbers=("railvib", "reference", "error", "tolerance"))  # fmt: skip
    if report is not None:
        from .report import verification_report

        try:
            written = verification_report(report, outcomes)
        except OSError as error:
            _fail(OSError(f"cannot write the report to --report {str(report)!r}: "
                          f"{error.strerror or error}"))  # fmt: skip
        _console().print(escape(f"wrote {', '.join(map(str, written))}"))
    if not all(o.passed for o in outcomes):
        raise typer.Exit(code=1)


@app.command("check-dynamic-analysis")
def check_dynamic_analysis(
    scenario: Annotated[
        Path | None, typer.Argument(help="A scenario file: its bridge gives L, n0 and n_T.")
    ] = None,
    speed: Annotated[str | None, typer.Option(help="Maximum line speed V: '250 km/h'.")] = None,
    span: Annotated[str | None, typer.Option(help="L (or L_Φ), e.g. '20 m'.")] = None,
    frequency: Annotated[str | None, typer.Option(help="First bending frequency n0.")] = None,
    torsional_frequency: Annotated[
        str | None, typer.Option(help="First torsional frequency n_T (V > 200 km/h, L < 40 m).")
    ] = None,
    v_over_n0_limit: Annotated[
        str | None, typer.Option(help="(v/n0)_lim from EN 1991-2 Annex F Table F.1/F.2, '5 m'.")
    ] = None,
    continuous: Annotated[bool, typer.Option("--continuous", help="A continuous bridge.")] = False,
    not_simple: Annotated[
        bool, typer.Option("--not-simple", help="Not a simple structure (Figure 6.9 note 1).")
    ] = False,
) -> None:
    """Walk EN 1991-2 Figure 6.9: is a dynamic analysis required? Prints each question, its
    answer and why; exit 0 not required, 1 required, 3 an input is missing."""
    from .io import load_scenario
    from .post.dynamic_analysis import requirement_of

    try:
        model = None if scenario is None else load_scenario(scenario)
        result = requirement_of(model, line_speed=speed, span=span, first_frequency=frequency,
                                torsional_frequency=torsional_frequency,
                                v_over_n0_limit=v_over_n0_limit, continuous=continuous,
                                simple_structure=not not_simple)  # fmt: skip
    except Exception as error:  # noqa: BLE001 - no foreign exception reaches a user
        _fail(error)
    console = _console()
    for step in result.steps:
        console.print(escape(f"{step.question}? {'yes' if step.answer else 'no'}: {step.reason} "
                             f"[{step.clause}]"), highlight=False, soft_wrap=True)  # fmt: skip
    console.print(escape(f"→ {result.outcome}"), highlight=False, soft_wrap=True)
    if result.required is not False:
        raise typer.Exit(code=1 if result.required else 3)


@app.command("report")
def report_command(
    results: Annotated[Path, typer.Argument(
        help="results.nc of railvib run, or a railvib sweep directory (or its sweep.nc).")],
    out: Annotated[Path | None, typer.Option(
        "--out", help="HTML file (default: report.html next to the results).")] = None,
    track: Annotated[
        str, typer.Option(help="ballasted or direct_fastening (EN 1990 A2).")
    ] = "ballasted",
    animation: Annotated[
        bool, typer.Option("--animation/--no-animation", help="Embed a GIF of the passage.")
    ] = True,
) -> None:
    """Write one self-contained HTML report of a run or a sweep (figures embedded)."""
    from .report import write_results_report

    target = out or (results if results.is_dir() else results.parent) / "report.html"
    try:
        path = write_results_report(results, target, track=track, animation=animation)
    except Exception as error:  # noqa: BLE001 - no foreign exception reaches a user
        _fail(error)
    _console().print(escape(f"wrote {path}"))


@app.command("animate")
def animate(
    results: Annotated[Path, typer.Argument(help="results.nc of railvib run.")],
    out: Annotated[Path | None, typer.Option(
        "--out", help="passage.gif (or .mp4 where ffmpeg is installed).")] = None,
    frames: Annotated[int, typer.Option(min=2, max=2000, help="Frames.")] = 60,
    fps: Annotated[int, typer.Option(min=1, max=60, help="Frames per second.")] = 15,
) -> None:
    """Animate a passage: deck (or rail) deflection along the recorded stations, with axles."""
    from .io import read_results
    from .post.passage_plots import save_passage_animation

    target = out or results.parent / "passage.gif"
    try:
        path = save_passage_animation(read_results(results), target, frames=frames, fps=fps)
    except Exception as error:  # noqa: BLE001 - no foreign exception reaches a user
        _fail(error)
    _console().print(escape(f"wrote {path}"))


@app.command("compile")
def compile_kernels() -> None:
    """Compile the numba kernels now (otherwise the first run does: 25 s to 2 min)."""
    import time

    from .compile import compile_kernels as run_compile
    from .compile import message

    start = time.perf_counter()
    with _console(stderr=True).status(message()):
        run_compile()
    _console().print(f"kernels compiled and cached ({time.perf_counter() - start:.1f} s)")


@app.command()
def schema() -> None:
    """Print the JSON Schema of scenario files (train: a list of vehicles or a catalogue name)."""
    from .scenario import Scenario

    _console().print_json(json.dumps(Scenario.model_json_schema()))


@app.command()
def docs(
    directory: Annotated[Path, typer.Argument(help="Where the pages go.")] = Path("docs/reference"),
    check: Annotated[bool, typer.Option("--check", help="Exit 1 if the pages differ.")] = False,
) -> None:
    """Write the reference pages of every model (Markdown, from the models) into DIRECTORY."""
    from .reference import main as reference_main

    code = reference_main([str(directory), *(["--check"] if check else [])])
    if code:
        raise typer.Exit(code=code)


if __name__ == "__main__":
    app()
