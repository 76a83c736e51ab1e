# Scaled reproduction for CPUs: 2 x 2 material points per cell (a quarter of the paper's points), same physics.
name: cpu
particles_per_cell: 2
# 1.8 point spacings (0.0125 m): the 8 nearest lattice neighbours plus self, clear of the 2-spacing shell where
# float rounding would flip 4 more neighbours in and out.
connectivity_radius: 0.0225
