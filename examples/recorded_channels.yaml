# Recording only what a study needs: a pitch-plane car over a 30 m deck followed by 3 s of free
# vibration, keeping the deck's station responses, the contact forces and the vehicle
# accelerations at every 4th step (output.channels, output.decimate). The run's memory is the
# recorded result plus a fixed working set; `railvib run` streams it into results.nc. Peaks
# of a decimated history are those of its samples; the energy balance uses every step.
name: recorded-channels
bridge: {type: simply_supported_beam, span: 30 m, bending_stiffness: 3.0e10,
         mass_per_length: 10000 kg/m, damping_ratio: 0.01, modes: 6}
train:
  - {type: pitch_plane_car}
speed: 160 km/h
solver: {after_exit: 3 s}
output:
  channels: [bridge_displacement, bridge_static_displacement, bridge_acceleration,
             contact_force, vehicle_acceleration]
  decimate: 4
