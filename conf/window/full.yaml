# One-step samples from every frame of every trajectory.
kind: full
bound: null
