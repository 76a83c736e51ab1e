# The paper's resolution: 4 x 4 material points per cell (25,600 points/m^2, ~2.3K particles per 0.3 m column).
name: paper
particles_per_cell: 4
connectivity_radius: 0.020
