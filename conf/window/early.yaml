# Physics-guided window: only frames with t / tau_c <= bound (tau_c = sqrt(H0 / g)), the mobilisation phase.
kind: early
bound: 1.0
