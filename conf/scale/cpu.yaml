# Scaled reproduction for CPUs: 2 x 2 material points per cell (a quarter of the paper's points), same physics.
name: cpu
particles_per_cell: 2
connectivity_radius: 0.025
