"""Warp kernels of one explicit MPM step: P2G, grid update with walls, G2P, and the stress update.

Two orderings are built from them: update-stress-last (USL: stress from the updated nodal velocities, inside
G2P) and update-stress-first (USF, the CB-Geo reference: stress from the momentum-based nodal velocity before
the internal forces are formed), which stays stable with linear shape functions where USL does not.

Several scenes share one launch: scene s owns nodes [s * nodes_per_scene, (s + 1) * nodes_per_scene) and
its particles carry s in ``scene_of``. Each scene steps with its own dt (``scene_dt``) and number of steps per
frame (``scene_steps``): a launch is one substep of the frame, and a scene whose steps for the frame are done sits
it out, so a scene's trajectory does not depend on the scenes batched with it. Grid node (i, j) of a scene sits
at ((i - pad) dx, (j - pad) dx), so the walls of the [0, Lx] x [0, Ly] box lie on nodes and ``pad`` ghost layers
carry the B-spline support.
"""

from __future__ import annotations

import functools
from types import SimpleNamespace

import warp as wp

from matgns.mpm.return_mapping import plane_strain_return

wp.set_module_options({"enable_backward": False})

LINEAR = 0
QUADRATIC = 1


@wp.struct
class GridSpec:
    dx: float
    inv_dx: float
    nx: int  # nodes along x per scene (including ghost layers)
    ny: int
    pad: int
    length_x: float  # wall positions: 0 and length_x
    length_y: float
    mass_threshold: float  # nodes lighter than this are treated as empty


@wp.struct
class SceneParams:
    """Per-scene material and loading constants, precomputed on the host."""

    sin_phi: float
    sin_psi: float
    k_mc: float  # 2 c cos(phi)
    tension: float  # effective tension cutoff
    lam: float  # Lame lambda
    shear: float  # G
    gravity: wp.vec2


@wp.func
def shape_weights(fx: float, shape: int) -> wp.vec4:
    """(base node offset, w0, w1, w2) for grid coordinate fx; linear uses w0, w1 only."""
    if shape == LINEAR:
        base = wp.floor(fx)
        fr = fx - base
        return wp.vec4(base, 1.0 - fr, fr, 0.0)
    base = wp.floor(fx - 0.5)
    fr = fx - base
    return wp.vec4(base, 0.5 * (1.5 - fr) * (1.5 - fr), 0.75 - (fr - 1.0) * (fr - 1.0), 0.5 * (fr - 0.5) * (fr - 0.5))


@wp.func
def shape_grads(fx: float, shape: int) -> wp.vec3:
    """dw/d(grid coordinate) for the same nodes as shape_weights; multiply by inv_dx for physical units."""
    if shape == LINEAR:
        return wp.vec3(-1.0, 1.0, 0.0)
    base = wp.floor(fx - 0.5)
    fr = fx - base
    return wp.vec3(fr - 1.5, -2.0 * (fr - 1.0), fr - 0.5)


@wp.func
def node_index(scene: int, i: int, j: int, grid: GridSpec) -> int:
    return (scene * grid.nx + i) * grid.ny + j


@wp.func
def within_grid(x: wp.vec2, grid: GridSpec) -> bool:
    """Finite and inside the ghost layers, so every support node exists (guards memory, not physics)."""
    margin = float(grid.pad - 1) * grid.dx
    ok_x = wp.isfinite(x[0]) and x[0] >= -margin and x[0] <= grid.length_x + margin
    ok_y = wp.isfinite(x[1]) and x[1] >= -margin and x[1] <= grid.length_y + margin
    return ok_x and ok_y


@wp.func
def grid_coord(x: wp.vec2, grid: GridSpec) -> wp.vec2:
    return wp.vec2(x[0] * grid.inv_dx + float(grid.pad), x[1] * grid.inv_dx + float(grid.pad))


UNILATERAL = 0
BILATERAL = 1


@wp.func
def wall_constraint(v_new: wp.vec2, v_old: wp.vec2, acc: wp.vec2, axis: int, inward: float, dt: float,
                    mu: float, contact: int) -> wp.vec4:
    """Apply one wall (normal along ``axis``, pointing ``inward`` = +1 or -1) to a node; (v_new, v_old) out.

    UNILATERAL: the wall only pushes. Inward-bound normal velocity is removed and the tangential velocity loses
    at most mu times that normal velocity change (Coulomb on the contact impulse); a node moving away is free.
    BILATERAL (the CB-Geo convention): the normal velocity is always zero, and friction mu |a_n| dt acts only
    while the nodal acceleration presses into the wall.
    """
    t_axis = 1 - axis
    vn = inward * v_new[axis]
    vt = v_new[t_axis]
    if contact == BILATERAL:
        a_n = inward * acc[axis]
        if a_n < 0.0:
            vt = wp.sign(vt) * wp.max(wp.abs(vt) - mu * (-a_n) * dt, 0.0)
        vn = 0.0
        v_old[axis] = 0.0
    elif vn < 0.0:
        vt = wp.sign(vt) * wp.max(wp.abs(vt) - mu * (-vn), 0.0)
        vn = 0.0
    v_new[axis] = inward * vn
    v_new[t_axis] = vt
    return wp.vec4(v_new[0], v_new[1], v_old[0], v_old[1])


@wp.func
def scene_active(scene_steps: wp.array(dtype=int), s: int, substep: int) -> bool:
    """Scene s takes part in this substep of the frame: scenes with fewer steps per frame (a larger dt) wait."""
    return substep < scene_steps[s]


@wp.func
def ramped_gravity(g: wp.vec2, frame_time: float, substep: int, dt: float, ramp: float) -> wp.vec2:
    """Gravity ramped linearly over ``ramp`` seconds (0: full from the start), at the end of this substep."""
    if ramp <= 0.0:
        return g
    return g * wp.min(1.0, (frame_time + float(substep + 1) * dt) / ramp)


@wp.kernel
def grid_update(
    grid: GridSpec,
    dt_scale: float,
    scene_dt: wp.array(dtype=float),
    scene_steps: wp.array(dtype=int),
    substep: int,
    damping: float,
    wall_friction: float,
    contact: int,
    grid_m: wp.array(dtype=float),
    grid_mv: wp.array(dtype=wp.vec2),
    grid_f: wp.array(dtype=wp.vec2),
    grid_v_old: wp.array(dtype=wp.vec2),
    grid_v: wp.array(dtype=wp.vec2),
):
    """Velocities from momenta, Cundall local damping, then the walls (see wall_constraint) with friction.

    Each scene steps with its own dt (``scene_dt``, times ``dt_scale``: 0 for USF's momentum-only pass)."""
    idx = wp.tid()
    scene = idx / (grid.nx * grid.ny)
    if not scene_active(scene_steps, scene, substep):
        return
    dt = dt_scale * scene_dt[scene]
    m = grid_m[idx]
    if m <= grid.mass_threshold:
        grid_v_old[idx] = wp.vec2(0.0, 0.0)
        grid_v[idx] = wp.vec2(0.0, 0.0)
        return
    v_old = grid_mv[idx] / m
    f = grid_f[idx]
    # Cundall local damping: a force opposing the velocity, proportional to the unbalanced force.
    f_damped = wp.vec2(
        f[0] - damping * wp.abs(f[0]) * wp.sign(v_old[0]),
        f[1] - damping * wp.abs(f[1]) * wp.sign(v_old[1]),
    )
    acc = f_damped / m
    v_new = v_old + acc * dt
    j = idx % grid.ny
    i = (idx / grid.ny) % grid.nx
    xi = float(i - grid.pad) * grid.dx
    yj = float(j - grid.pad) * grid.dx
    eps = 1.0e-6 * grid.dx
    # Nodes on a wall and the ghost layers behind it belong to that wall.
    out = wp.vec4(v_new[0], v_new[1], v_old[0], v_old[1])
    if xi <= eps:
        out = wall_constraint(v_new, v_old, acc, 0, 1.0, dt, wall_friction, contact)
    elif xi >= grid.length_x - eps:
        out = wall_constraint(v_new, v_old, acc, 0, -1.0, dt, wall_friction, contact)
    v_new = wp.vec2(out[0], out[1])
    v_old = wp.vec2(out[2], out[3])
    if yj <= eps:
        out = wall_constraint(v_new, v_old, acc, 1, 1.0, dt, wall_friction, contact)
    elif yj >= grid.length_y - eps:
        out = wall_constraint(v_new, v_old, acc, 1, -1.0, dt, wall_friction, contact)
    grid_v[idx] = wp.vec2(out[0], out[1])
    grid_v_old[idx] = wp.vec2(out[2], out[3])


@wp.struct
class Stencil:
    """The nodes a point talks to: base node, per-axis weights and weight derivatives (grid units)."""

    wx: wp.vec3
    wy: wp.vec3
    gx: wp.vec3
    gy: wp.vec3
    bx: int
    by: int


@wp.func
def stencil(x: wp.vec2, grid: GridSpec, shape: int) -> Stencil:
    fx = grid_coord(x, grid)
    wx = shape_weights(fx[0], shape)
    wy = shape_weights(fx[1], shape)
    st = Stencil()
    st.wx = wp.vec3(wx[1], wx[2], wx[3])
    st.wy = wp.vec3(wy[1], wy[2], wy[3])
    st.gx = shape_grads(fx[0], shape)
    st.gy = shape_grads(fx[1], shape)
    st.bx = int(wx[0])
    st.by = int(wy[0])
    return st


@wp.func
def stencil_weight(st: Stencil, a: int, b: int) -> float:
    return st.wx[a] * st.wy[b]


@wp.func
def stencil_grad(st: Stencil, a: int, b: int, grid: GridSpec) -> wp.vec2:
    return wp.vec2(st.gx[a] * st.wy[b], st.wx[a] * st.gy[b]) * grid.inv_dx


@wp.func
def stencil_node(st: Stencil, a: int, b: int, scene: int, grid: GridSpec) -> int:
    return node_index(scene, st.bx + a, st.by + b, grid)


@wp.func
def stencil_position(st: Stencil, a: int, b: int, grid: GridSpec) -> wp.vec2:
    return wp.vec2(float(st.bx + a - grid.pad), float(st.by + b - grid.pad)) * grid.dx


@wp.func
def constitutive_update(
    p: int,
    s: int,
    vel_grad: wp.mat22,
    dt: float,
    sp: SceneParams,
    stress: wp.array(dtype=wp.vec4),
    volume: wp.array(dtype=float),
    fallbacks: wp.array(dtype=int),
) -> wp.vec4:
    """Jaumann-rotated elastic trial stress from the strain increment, return mapping (its apex fallbacks counted
    in ``fallbacks[s]``, s the scene), volume update."""
    de = 0.5 * (vel_grad + wp.transpose(vel_grad)) * dt  # plane strain: d eps_zz = 0
    spin = 0.5 * (vel_grad - wp.transpose(vel_grad)) * dt
    sig = stress[p]
    sig2 = wp.mat22(sig[0], sig[2], sig[2], sig[1])
    sig2 = sig2 + spin * sig2 - sig2 * spin
    tr = de[0, 0] + de[1, 1]
    sig2 = sig2 + sp.lam * tr * wp.identity(n=2, dtype=float) + 2.0 * sp.shear * de
    trial = wp.vec4(sig2[0, 0], sig2[1, 1], 0.5 * (sig2[0, 1] + sig2[1, 0]), sig[3] + sp.lam * tr)
    new_sig = plane_strain_return(trial, sp.sin_phi, sp.sin_psi, sp.k_mc, sp.tension, sp.lam / (2.0 * sp.shear),
                                  fallbacks, s)  # fmt: skip
    stress[p] = new_sig
    volume[p] = volume[p] * wp.determinant(wp.identity(n=2, dtype=float) + vel_grad * dt)
    return new_sig


@wp.func
def keep_inside(x_new: wp.vec2, vp: wp.vec2, grid: GridSpec) -> wp.vec4:
    """Quadratic B-splines reach past the wall nodes, so a point can overshoot a wall by a sliver: put it back
    on the wall and drop its velocity into the wall. Overshoots of half a cell or more are left to be reported.
    Returns (x, v)."""
    slack = 0.5 * grid.dx
    if x_new[0] < 0.0 and x_new[0] > -slack:
        x_new = wp.vec2(0.0, x_new[1])
        vp = wp.vec2(wp.max(vp[0], 0.0), vp[1])
    if x_new[0] > grid.length_x and x_new[0] < grid.length_x + slack:
        x_new = wp.vec2(grid.length_x, x_new[1])
        vp = wp.vec2(wp.min(vp[0], 0.0), vp[1])
    if x_new[1] < 0.0 and x_new[1] > -slack:
        x_new = wp.vec2(x_new[0], 0.0)
        vp = wp.vec2(vp[0], wp.max(vp[1], 0.0))
    if x_new[1] > grid.length_y and x_new[1] < grid.length_y + slack:
        x_new = wp.vec2(x_new[0], grid.length_y)
        vp = wp.vec2(vp[0], wp.min(vp[1], 0.0))
    return wp.vec4(x_new[0], x_new[1], vp[0], vp[1])


@wp.func
def wall_normal_from_grid(vp: wp.vec2, v_pic: wp.vec2, st: Stencil, grid: GridSpec, support: int) -> wp.vec2:
    """A point whose stencil reaches a side-wall node takes its velocity normal to that wall from the grid (PIC).

    Under pure FLIP a point keeps v + dv; next to a wall the interpolated dv removes only the wall node's share of
    its approach velocity, so the next P2G hands the wall node a fresh approach velocity, the wall removes it again
    and friction charges mu times it, step after step, while the FLIP memory of the tangential velocity carries the
    points up: flow into a wall climbed it, higher as the grid refined (issue 23: 0.30 m at cell 0.0125 m for a
    0.16 m column). Taking the normal component from the constrained grid ends the regeneration (taking the
    tangential one instead ends it too; either alone suffices, measured). The tangential component stays FLIP.
    The floor keeps pure FLIP: the same rule there moves the sliding block to 1.023 of the Coulomb distance (the
    default wall 0.999), and nothing climbs a floor. README "MPM validation", benchmarks/wall_impact.py.
    """
    first_x = st.bx - grid.pad
    cells_x = int(grid.length_x * grid.inv_dx + 0.5)
    out = vp
    if first_x <= 0 or first_x + support - 1 >= cells_x:
        out = wp.vec2(v_pic[0], vp[1])
    return out


@functools.cache
def particle_kernels(shape: int) -> SimpleNamespace:
    """The particle kernels for one shape function, with the support size a compile-time constant.

    Unrolled 2x2 (linear) or 3x3 (quadratic) node loops run ~20% faster on the CPU than a runtime-sized loop.
    """
    if shape not in (LINEAR, QUADRATIC):
        raise ValueError(f"shape={shape!r}; allowed: {LINEAR} (linear) or {QUADRATIC} (quadratic)")
    SHAPE = shape  # noqa: N806 (captured by the kernels as compile-time constants)
    SUPPORT = 2 if shape == LINEAR else 3  # noqa: N806
    module = f"matgns_mpm_particles_{'linear' if shape == LINEAR else 'quadratic'}"

    @wp.func
    def scatter_force(
        st: Stencil, s: int, sig: wp.vec4, vol: float, mp: float, g: wp.vec2, grid: GridSpec,
        grid_f: wp.array(dtype=wp.vec2),
    ):  # fmt: skip
        """Internal (-V sigma grad w) plus gravity (w m g) forces onto the stencil's nodes."""
        sig2 = wp.mat22(sig[0], sig[2], sig[2], sig[1])
        for a in range(SUPPORT):
            for b in range(SUPPORT):
                force = -vol * (sig2 * stencil_grad(st, a, b, grid)) + stencil_weight(st, a, b) * mp * g
                wp.atomic_add(grid_f, stencil_node(st, a, b, s, grid), force)

    @wp.kernel(module=module)
    def p2g(
        grid: GridSpec,
        scenes: wp.array(dtype=SceneParams),
        scene_of: wp.array(dtype=int),
        x: wp.array(dtype=wp.vec2),
        v: wp.array(dtype=wp.vec2),
        affine: wp.array(dtype=wp.mat22),
        stress: wp.array(dtype=wp.vec4),
        volume: wp.array(dtype=float),
        mass: wp.array(dtype=float),
        scene_dt: wp.array(dtype=float),
        scene_steps: wp.array(dtype=int),
        substep: int,
        frame_time: float,
        gravity_ramp: float,
        with_force: int,
        grid_m: wp.array(dtype=float),
        grid_mv: wp.array(dtype=wp.vec2),
        grid_f: wp.array(dtype=wp.vec2),
    ):
        """Scatter mass and momentum (APIC-corrected), and the internal + gravity force when with_force == 1."""
        p = wp.tid()
        xp = x[p]
        s = scene_of[p]
        if not within_grid(xp, grid) or not scene_active(scene_steps, s, substep):
            return
        st = stencil(xp, grid, SHAPE)
        mp = mass[p]
        for a in range(SUPPORT):
            for b in range(SUPPORT):
                w = stencil_weight(st, a, b)
                idx = stencil_node(st, a, b, s, grid)
                wp.atomic_add(grid_m, idx, w * mp)
                wp.atomic_add(grid_mv, idx, w * mp * (v[p] + affine[p] * (stencil_position(st, a, b, grid) - xp)))
        if with_force == 1:
            g = ramped_gravity(scenes[s].gravity, frame_time, substep, scene_dt[s], gravity_ramp)
            scatter_force(st, s, stress[p], volume[p], mp, g, grid, grid_f)

    @wp.kernel(module=module)
    def stress_and_force(
        grid: GridSpec,
        scenes: wp.array(dtype=SceneParams),
        scene_of: wp.array(dtype=int),
        scene_dt: wp.array(dtype=float),
        scene_steps: wp.array(dtype=int),
        substep: int,
        frame_time: float,
        gravity_ramp: float,
        grid_v: wp.array(dtype=wp.vec2),
        x: wp.array(dtype=wp.vec2),
        stress: wp.array(dtype=wp.vec4),
        volume: wp.array(dtype=float),
        mass: wp.array(dtype=float),
        grid_f: wp.array(dtype=wp.vec2),
        fallbacks: wp.array(dtype=int),
    ):
        """Update-stress-first: strain rate from the momentum-based nodal velocity, then the forces it makes."""
        p = wp.tid()
        xp = x[p]
        s = scene_of[p]
        if not within_grid(xp, grid) or not scene_active(scene_steps, s, substep):
            return
        dt = scene_dt[s]
        st = stencil(xp, grid, SHAPE)
        vel_grad = wp.mat22(0.0, 0.0, 0.0, 0.0)
        for a in range(SUPPORT):
            for b in range(SUPPORT):
                vel_grad = vel_grad + wp.outer(grid_v[stencil_node(st, a, b, s, grid)], stencil_grad(st, a, b, grid))
        sp = scenes[s]
        new_sig = constitutive_update(p, s, vel_grad, dt, sp, stress, volume, fallbacks)
        g = ramped_gravity(sp.gravity, frame_time, substep, dt, gravity_ramp)
        scatter_force(st, s, new_sig, volume[p], mass[p], g, grid, grid_f)

    @wp.kernel(module=module)
    def g2p(
        grid: GridSpec,
        scenes: wp.array(dtype=SceneParams),
        scene_of: wp.array(dtype=int),
        scene_dt: wp.array(dtype=float),
        scene_steps: wp.array(dtype=int),
        substep: int,
        flip_ratio: float,
        apic: int,
        wall_normal_pic: int,
        with_stress: int,
        grid_v_old: wp.array(dtype=wp.vec2),
        grid_v: wp.array(dtype=wp.vec2),
        x: wp.array(dtype=wp.vec2),
        v: wp.array(dtype=wp.vec2),
        affine: wp.array(dtype=wp.mat22),
        stress: wp.array(dtype=wp.vec4),
        volume: wp.array(dtype=float),
        bad_particle: wp.array(dtype=int),
        fallbacks: wp.array(dtype=int),
    ):
        """Velocity (FLIP/PIC blend or APIC; wall-normal components from the grid when wall_normal_pic == 1) and
        position; the stress too when with_stress == 1 (USL)."""
        p = wp.tid()
        xp = x[p]
        s = scene_of[p]
        if not within_grid(xp, grid):
            wp.atomic_min(bad_particle, 0, p)
            return
        if not scene_active(scene_steps, s, substep):
            return
        dt = scene_dt[s]
        st = stencil(xp, grid, SHAPE)
        v_pic = wp.vec2(0.0, 0.0)
        dv = wp.vec2(0.0, 0.0)
        vel_grad = wp.mat22(0.0, 0.0, 0.0, 0.0)
        b_mat = wp.mat22(0.0, 0.0, 0.0, 0.0)
        for a in range(SUPPORT):
            for b in range(SUPPORT):
                w = stencil_weight(st, a, b)
                idx = stencil_node(st, a, b, s, grid)
                vi = grid_v[idx]
                v_pic = v_pic + w * vi
                dv = dv + w * (vi - grid_v_old[idx])
                vel_grad = vel_grad + wp.outer(vi, stencil_grad(st, a, b, grid))
                b_mat = b_mat + w * wp.outer(vi, stencil_position(st, a, b, grid) - xp)
        vp = flip_ratio * (v[p] + dv) + (1.0 - flip_ratio) * v_pic
        if wall_normal_pic == 1:
            vp = wall_normal_from_grid(vp, v_pic, st, grid, SUPPORT)
        if apic == 1:
            # B D^-1 with D = dx^2/4 (quadratic B-spline) or dx^2/3 (linear, the usual approximation).
            d_inv = 4.0 * grid.inv_dx * grid.inv_dx
            if SHAPE == LINEAR:
                d_inv = 3.0 * grid.inv_dx * grid.inv_dx
            affine[p] = b_mat * d_inv
            vp = v_pic
        moved = keep_inside(xp + dt * v_pic, vp, grid)
        x_new = wp.vec2(moved[0], moved[1])
        v[p] = wp.vec2(moved[2], moved[3])
        x[p] = x_new
        new_sig = stress[p]
        if with_stress == 1:
            new_sig = constitutive_update(p, s, vel_grad, dt, scenes[s], stress, volume, fallbacks)
        finite = wp.isfinite(x_new[0]) and wp.isfinite(x_new[1]) and wp.isfinite(new_sig[0]) and wp.isfinite(new_sig[1])
        inside = x_new[0] >= 0.0 and x_new[0] <= grid.length_x and x_new[1] >= 0.0 and x_new[1] <= grid.length_y
        if not (finite and inside):
            wp.atomic_min(bad_particle, 0, p)

    return SimpleNamespace(p2g=p2g, stress_and_force=stress_and_force, g2p=g2p)
