# The MPM solver (matgns.mpm.SolverConfig) and the base material (matgns.mpm.MohrCoulomb); SI units.
# Reference CB-Geo set-up: 1 x 1 m box, cell 0.025 m, Cundall damping 0.05, wall friction 0.4,
# frames every 0.0025 s, 400 frames. Particles per cell come from the `scale` group.
cell_size: 0.025
domain: [1.0, 1.0]
particles_per_cell: ${scale.particles_per_cell}
shape: linear          # linear | quadratic (B-spline)
transfer: flip         # flip (FLIP/PIC blend) | apic
scheme: usf            # usf (update stress first, as CB-Geo) | usl
flip_ratio: 1.0          # pure FLIP, as CB-Geo (a per-step PIC share makes dissipation grow as dt shrinks)
damping: 0.05
wall_friction: 0.4
wall_contact: unilateral  # unilateral (walls only push) | bilateral (CB-Geo: zero normal velocity always)
wall_normal_transfer: pic  # pic: points next to a side wall take the wall-normal velocity from the grid (issue 23;
                           # flip, the behaviour before, lets flow into a wall climb it, worse as the cell shrinks)
scene_time_step: per_scene  # per_scene: each scene of a launch keeps its own dt, so batch-mates change nothing;
                            # shared: one dt per launch, the smallest any scene needs (the behaviour before issue 27)
courant: 0.5           # dt = courant * dx / c_p, unless dt is set (see README: speed-accuracy trade)
dt: null               # explicit: must divide frame_dt (frame_dt / n s) and stay under the CFL limit; never changed
gravity: 9.81
gravity_ramp: 0.0
frame_dt: ${scale.frame_dt}      # the interval between recorded frames = one GNS step (the scale's choice)
num_frames: ${scale.num_frames}  # frames after the initial one: 1 s at either scale
empty_node_mass_fraction: 1.0e-6
max_cfl_velocity: 0.5
device: auto           # auto (CUDA if present) | cpu | cuda:N
material:
  friction_angle: 30.0
  cohesion: 100.0
  density: 1800.0
  youngs_modulus: 2.0e6  # the paper's table says 2 GPa; the group's CB-Geo inputs use 2e6 Pa
  poisson_ratio: 0.3
  tension_cutoff: 50.0
  dilatancy_angle: 0.0
