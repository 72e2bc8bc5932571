# Flexible track only near the deck (track.flexible_length): a pitch-plane car on a ballasted
# track crossing a 15 m simply supported deck. The track is modelled 25 m before the deck and
# 25 m after it, with the rails pinned at those ends (required) and the supports stiffened on a
# ramp over the outer 12.5 m so that a wheel enters smoothly; beyond the window the wheels ride
# on rigid ground, lowered by each wheel's static sinking on the track so that the car enters
# level (docs/theory/track.md, "Flexible track window"). The car starts 30 m before
# the deck, on rigid ground. For long trains this keeps the track model (and its modes) to the
# window instead of every wheel position of the run.
name: track-window
bridge: {type: simply_supported_beam, span: 15 m, bending_stiffness: 3.0e10 N*m^2,
         mass_per_length: 10 t/m, damping_ratio: 0.01, modes: 4}
train:
  - {type: pitch_plane_car}
speed: 60 m/s
contact: {type: hertz, wheel_radius: 0.46 m}
track:
  type: rails_on_pads
  rails: 1                        # one beam carrying both rails (a 2-D model)
  sleeper_spacing: 0.6 m
  support:
    pads: {stiffness: 120 MN/m, damping: 50 kN*s/m}
    sleepers: {mass: 150 kg, ballast_stiffness: 100 MN/m, ballast_damping: 80 kN*s/m,
               ballast_mass: 300 kg, subgrade_stiffness: 80 MN/m}
  ends: pinned                    # required with flexible_length
  flexible_length: 25 m           # at least 4π/β (10.4 m here); 2× the car's wheel spread + a few m
  cutoff_frequency: 150 Hz
solver: {approach: 30 m, after_exit: 0.1 s}
