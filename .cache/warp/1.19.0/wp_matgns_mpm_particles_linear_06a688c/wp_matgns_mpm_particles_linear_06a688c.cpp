#define WP_NO_BFLOAT16

#define WP_TILE_BLOCK_DIM 1
#define WP_NO_CRT
#include "builtin.h"
#include "deterministic.h"

#define builtin_tid1d() wp::linear_tid<wp_linear_tid>(task_index, dim)
#define builtin_tid2d(x, y) wp::tid(x, y, task_index, dim)
#define builtin_tid3d(x, y, z) wp::tid(x, y, z, task_index, dim)
#define builtin_tid4d(x, y, z, w) wp::tid(x, y, z, w, task_index, dim)

#define builtin_block_dim() wp::block_dim()


// avoid namespacing of float type for casting to float type, this is to avoid wp::float(x), which is not valid in C++
#define float(x) cast_float(x)
#define adj_float(x, adj_x, adj_ret) adj_cast_float(x, adj_x, adj_ret)

#define int(x) cast_int(x)
#define adj_int(x, adj_x, adj_ret) adj_cast_int(x, adj_x, adj_ret)


struct GridSpec_2badfcc9
{
    wp::float32 dx;
    wp::float32 inv_dx;
    wp::int32 nx;
    wp::int32 ny;
    wp::int32 pad;
    wp::float32 length_x;
    wp::float32 length_y;
    wp::float32 mass_threshold;


    GridSpec_2badfcc9() = default;
    CUDA_CALLABLE GridSpec_2badfcc9(wp::float32 const& dx,
    wp::float32 const& inv_dx = {},
    wp::int32 const& nx = {},
    wp::int32 const& ny = {},
    wp::int32 const& pad = {},
    wp::float32 const& length_x = {},
    wp::float32 const& length_y = {},
    wp::float32 const& mass_threshold = {})
        : dx{dx}
        , inv_dx{inv_dx}
        , nx{nx}
        , ny{ny}
        , pad{pad}
        , length_x{length_x}
        , length_y{length_y}
        , mass_threshold{mass_threshold}

    {
    }

    CUDA_CALLABLE GridSpec_2badfcc9& operator += (const GridSpec_2badfcc9& rhs)
    {    dx += rhs.dx;
    inv_dx += rhs.inv_dx;
    nx += rhs.nx;
    ny += rhs.ny;
    pad += rhs.pad;
    length_x += rhs.length_x;
    length_y += rhs.length_y;
    mass_threshold += rhs.mass_threshold;

        return *this;}

};

static CUDA_CALLABLE void adj_GridSpec_2badfcc9(wp::float32 const&,
    wp::float32 const&,
    wp::int32 const&,
    wp::int32 const&,
    wp::int32 const&,
    wp::float32 const&,
    wp::float32 const&,
    wp::float32 const&,
    wp::float32 & adj_dx,
    wp::float32 & adj_inv_dx,
    wp::int32 & adj_nx,
    wp::int32 & adj_ny,
    wp::int32 & adj_pad,
    wp::float32 & adj_length_x,
    wp::float32 & adj_length_y,
    wp::float32 & adj_mass_threshold,
    GridSpec_2badfcc9 & adj_ret)
{
    adj_dx += adj_ret.dx;
    adj_inv_dx += adj_ret.inv_dx;
    adj_nx += adj_ret.nx;
    adj_ny += adj_ret.ny;
    adj_pad += adj_ret.pad;
    adj_length_x += adj_ret.length_x;
    adj_length_y += adj_ret.length_y;
    adj_mass_threshold += adj_ret.mass_threshold;
}

// Required when compiling adjoints.
CUDA_CALLABLE GridSpec_2badfcc9 add(const GridSpec_2badfcc9& a, const GridSpec_2badfcc9& b)
{
    return GridSpec_2badfcc9();
}

CUDA_CALLABLE void adj_atomic_add(GridSpec_2badfcc9* p, GridSpec_2badfcc9 t)
{
    wp::adj_atomic_add(&p->dx, t.dx);
    wp::adj_atomic_add(&p->inv_dx, t.inv_dx);
    wp::adj_atomic_add(&p->nx, t.nx);
    wp::adj_atomic_add(&p->ny, t.ny);
    wp::adj_atomic_add(&p->pad, t.pad);
    wp::adj_atomic_add(&p->length_x, t.length_x);
    wp::adj_atomic_add(&p->length_y, t.length_y);
    wp::adj_atomic_add(&p->mass_threshold, t.mass_threshold);
}




struct ReturnResult_9c597d10
{
    wp::vec_t<3, wp::float64> stress;
    wp::vec_t<3, wp::float64> dlam;
    wp::int32 active;


    ReturnResult_9c597d10() = default;
    CUDA_CALLABLE ReturnResult_9c597d10(wp::vec_t<3, wp::float64> const& stress,
    wp::vec_t<3, wp::float64> const& dlam = {},
    wp::int32 const& active = {})
        : stress{stress}
        , dlam{dlam}
        , active{active}

    {
    }

    CUDA_CALLABLE ReturnResult_9c597d10& operator += (const ReturnResult_9c597d10& rhs)
    {    stress += rhs.stress;
    dlam += rhs.dlam;
    active += rhs.active;

        return *this;}

};

static CUDA_CALLABLE void adj_ReturnResult_9c597d10(wp::vec_t<3, wp::float64> const&,
    wp::vec_t<3, wp::float64> const&,
    wp::int32 const&,
    wp::vec_t<3, wp::float64> & adj_stress,
    wp::vec_t<3, wp::float64> & adj_dlam,
    wp::int32 & adj_active,
    ReturnResult_9c597d10 & adj_ret)
{
    adj_stress += adj_ret.stress;
    adj_dlam += adj_ret.dlam;
    adj_active += adj_ret.active;
}

// Required when compiling adjoints.
CUDA_CALLABLE ReturnResult_9c597d10 add(const ReturnResult_9c597d10& a, const ReturnResult_9c597d10& b)
{
    return ReturnResult_9c597d10();
}

CUDA_CALLABLE void adj_atomic_add(ReturnResult_9c597d10* p, ReturnResult_9c597d10 t)
{
    wp::adj_atomic_add(&p->stress, t.stress);
    wp::adj_atomic_add(&p->dlam, t.dlam);
    wp::adj_atomic_add(&p->active, t.active);
}




struct SceneParams_cc0d9e86
{
    wp::float32 sin_phi;
    wp::float32 sin_psi;
    wp::float32 k_mc;
    wp::float32 tension;
    wp::float32 lam;
    wp::float32 shear;
    wp::vec_t<2, wp::float32> gravity;


    SceneParams_cc0d9e86() = default;
    CUDA_CALLABLE SceneParams_cc0d9e86(wp::float32 const& sin_phi,
    wp::float32 const& sin_psi = {},
    wp::float32 const& k_mc = {},
    wp::float32 const& tension = {},
    wp::float32 const& lam = {},
    wp::float32 const& shear = {},
    wp::vec_t<2, wp::float32> const& gravity = {})
        : sin_phi{sin_phi}
        , sin_psi{sin_psi}
        , k_mc{k_mc}
        , tension{tension}
        , lam{lam}
        , shear{shear}
        , gravity{gravity}

    {
    }

    CUDA_CALLABLE SceneParams_cc0d9e86& operator += (const SceneParams_cc0d9e86& rhs)
    {    sin_phi += rhs.sin_phi;
    sin_psi += rhs.sin_psi;
    k_mc += rhs.k_mc;
    tension += rhs.tension;
    lam += rhs.lam;
    shear += rhs.shear;
    gravity += rhs.gravity;

        return *this;}

};

static CUDA_CALLABLE void adj_SceneParams_cc0d9e86(wp::float32 const&,
    wp::float32 const&,
    wp::float32 const&,
    wp::float32 const&,
    wp::float32 const&,
    wp::float32 const&,
    wp::vec_t<2, wp::float32> const&,
    wp::float32 & adj_sin_phi,
    wp::float32 & adj_sin_psi,
    wp::float32 & adj_k_mc,
    wp::float32 & adj_tension,
    wp::float32 & adj_lam,
    wp::float32 & adj_shear,
    wp::vec_t<2, wp::float32> & adj_gravity,
    SceneParams_cc0d9e86 & adj_ret)
{
    adj_sin_phi += adj_ret.sin_phi;
    adj_sin_psi += adj_ret.sin_psi;
    adj_k_mc += adj_ret.k_mc;
    adj_tension += adj_ret.tension;
    adj_lam += adj_ret.lam;
    adj_shear += adj_ret.shear;
    adj_gravity += adj_ret.gravity;
}

// Required when compiling adjoints.
CUDA_CALLABLE SceneParams_cc0d9e86 add(const SceneParams_cc0d9e86& a, const SceneParams_cc0d9e86& b)
{
    return SceneParams_cc0d9e86();
}

CUDA_CALLABLE void adj_atomic_add(SceneParams_cc0d9e86* p, SceneParams_cc0d9e86 t)
{
    wp::adj_atomic_add(&p->sin_phi, t.sin_phi);
    wp::adj_atomic_add(&p->sin_psi, t.sin_psi);
    wp::adj_atomic_add(&p->k_mc, t.k_mc);
    wp::adj_atomic_add(&p->tension, t.tension);
    wp::adj_atomic_add(&p->lam, t.lam);
    wp::adj_atomic_add(&p->shear, t.shear);
    wp::adj_atomic_add(&p->gravity, t.gravity);
}




// /work/main/src/matgns/mpm/kernels.py:79
static bool within_grid_0(
    wp::vec_t<2, wp::float32> var_x,
    GridSpec_2badfcc9 var_grid)
{
    //---------
    // primal vars
    wp::int32* var_0;
    const wp::int32 var_1 = 1;
    wp::int32 var_2;
    wp::int32 var_3;
    wp::float32 var_4;
    wp::float32* var_5;
    wp::float32 var_6;
    wp::float32 var_7;
    bool var_8;
    const wp::int32 var_9 = 0;
    wp::float32 var_10;
    bool var_11;
    const wp::int32 var_12 = 0;
    wp::float32 var_13;
    wp::float32 var_14;
    bool var_15;
    const wp::int32 var_16 = 0;
    wp::float32 var_17;
    wp::float32* var_18;
    wp::float32 var_19;
    wp::float32 var_20;
    bool var_21;
    bool var_22;
    const wp::int32 var_23 = 1;
    wp::float32 var_24;
    bool var_25;
    const wp::int32 var_26 = 1;
    wp::float32 var_27;
    wp::float32 var_28;
    bool var_29;
    const wp::int32 var_30 = 1;
    wp::float32 var_31;
    wp::float32* var_32;
    wp::float32 var_33;
    wp::float32 var_34;
    bool var_35;
    bool var_36;
    //---------
    // forward
    // def within_grid(x: wp.vec2, grid: GridSpec) -> bool:                                   <L 80>
    // margin = float(grid.pad - 1) * grid.dx                                                 <L 82>
    var_0 = &((var_grid).pad);
    var_3 = wp::load(var_0);
    var_2 = wp::sub(var_3, var_1);
    var_4 = wp::float(var_2);
    var_5 = &((var_grid).dx);
    var_7 = wp::load(var_5);
    var_6 = wp::mul(var_4, var_7);
    // ok_x = wp.isfinite(x[0]) and x[0] >= -margin and x[0] <= grid.length_x + margin        <L 83>
    var_10 = wp::extract(var_x, var_9);
    var_11 = wp::isfinite(var_10);
    var_8 = var_11;
    if (var_8) {
        var_13 = wp::extract(var_x, var_12);
        var_14 = wp::neg(var_6);
        var_15 = (var_13 >= var_14);
        var_8 = var_8 && var_15;
    }
    if (var_8) {
        var_17 = wp::extract(var_x, var_16);
        var_18 = &((var_grid).length_x);
        var_20 = wp::load(var_18);
        var_19 = wp::add(var_20, var_6);
        var_21 = (var_17 <= var_19);
        var_8 = var_8 && var_21;
    }
    // ok_y = wp.isfinite(x[1]) and x[1] >= -margin and x[1] <= grid.length_y + margin        <L 84>
    var_24 = wp::extract(var_x, var_23);
    var_25 = wp::isfinite(var_24);
    var_22 = var_25;
    if (var_22) {
        var_27 = wp::extract(var_x, var_26);
        var_28 = wp::neg(var_6);
        var_29 = (var_27 >= var_28);
        var_22 = var_22 && var_29;
    }
    if (var_22) {
        var_31 = wp::extract(var_x, var_30);
        var_32 = &((var_grid).length_y);
        var_34 = wp::load(var_32);
        var_33 = wp::add(var_34, var_6);
        var_35 = (var_31 <= var_33);
        var_22 = var_22 && var_35;
    }
    // return ok_x and ok_y                                                                   <L 85>
    var_36 = var_8;
    if (var_36) {
        var_36 = var_36 && var_22;
    }
    return var_36;
}


// /work/main/src/matgns/mpm/kernels.py:88
static wp::vec_t<2, wp::float32> grid_coord_0(
    wp::vec_t<2, wp::float32> var_x,
    GridSpec_2badfcc9 var_grid)
{
    //---------
    // primal vars
    const wp::int32 var_0 = 0;
    wp::float32 var_1;
    wp::float32* var_2;
    wp::float32 var_3;
    wp::float32 var_4;
    wp::int32* var_5;
    wp::float32 var_6;
    wp::int32 var_7;
    wp::float32 var_8;
    const wp::int32 var_9 = 1;
    wp::float32 var_10;
    wp::float32* var_11;
    wp::float32 var_12;
    wp::float32 var_13;
    wp::int32* var_14;
    wp::float32 var_15;
    wp::int32 var_16;
    wp::float32 var_17;
    wp::vec_t<2, wp::float32> var_18;
    //---------
    // forward
    // def grid_coord(x: wp.vec2, grid: GridSpec) -> wp.vec2:                                 <L 89>
    // return wp.vec2(x[0] * grid.inv_dx + float(grid.pad), x[1] * grid.inv_dx + float(grid.pad))       <L 90>
    var_1 = wp::extract(var_x, var_0);
    var_2 = &((var_grid).inv_dx);
    var_4 = wp::load(var_2);
    var_3 = wp::mul(var_1, var_4);
    var_5 = &((var_grid).pad);
    var_7 = wp::load(var_5);
    var_6 = wp::float(var_7);
    var_8 = wp::add(var_3, var_6);
    var_10 = wp::extract(var_x, var_9);
    var_11 = &((var_grid).inv_dx);
    var_13 = wp::load(var_11);
    var_12 = wp::mul(var_10, var_13);
    var_14 = &((var_grid).pad);
    var_16 = wp::load(var_14);
    var_15 = wp::float(var_16);
    var_17 = wp::add(var_12, var_15);
    var_18 = wp::vec_t<2, wp::float32>(var_8, var_17);
    return var_18;
}


// /work/main/src/matgns/mpm/kernels.py:52
static wp::vec_t<4, wp::float32> shape_weights_0(
    wp::float32 var_fx,
    wp::int32 var_shape)
{
    //---------
    // primal vars
    const wp::int32 var_0 = 0;
    bool var_1;
    wp::float32 var_2;
    wp::float32 var_3;
    const wp::float32 var_4 = 1.0;
    wp::float32 var_5;
    const wp::float32 var_6 = 0.0;
    wp::vec_t<4, wp::float32> var_7;
    const wp::float32 var_8 = 0.5;
    wp::float32 var_9;
    wp::float32 var_10;
    wp::float32 var_11;
    const wp::float32 var_12 = 0.5;
    const wp::float32 var_13 = 1.5;
    wp::float32 var_14;
    wp::float32 var_15;
    const wp::float32 var_16 = 1.5;
    wp::float32 var_17;
    wp::float32 var_18;
    const wp::float32 var_19 = 0.75;
    const wp::float32 var_20 = 1.0;
    wp::float32 var_21;
    const wp::float32 var_22 = 1.0;
    wp::float32 var_23;
    wp::float32 var_24;
    wp::float32 var_25;
    const wp::float32 var_26 = 0.5;
    const wp::float32 var_27 = 0.5;
    wp::float32 var_28;
    wp::float32 var_29;
    const wp::float32 var_30 = 0.5;
    wp::float32 var_31;
    wp::float32 var_32;
    wp::vec_t<4, wp::float32> var_33;
    //---------
    // forward
    // def shape_weights(fx: float, shape: int) -> wp.vec4:                                   <L 53>
    // if shape == LINEAR:                                                                    <L 55>
    var_1 = (var_shape == var_0);
    if (var_1) {
        // base = wp.floor(fx)                                                                <L 56>
        var_2 = wp::floor(var_fx);
        // fr = fx - base                                                                     <L 57>
        var_3 = wp::sub(var_fx, var_2);
        // return wp.vec4(base, 1.0 - fr, fr, 0.0)                                            <L 58>
        var_5 = wp::sub(var_4, var_3);
        var_7 = wp::vec_t<4, wp::float32>(var_2, var_5, var_3, var_6);
        return var_7;
    }
    // base = wp.floor(fx - 0.5)                                                              <L 59>
    var_9 = wp::sub(var_fx, var_8);
    var_10 = wp::floor(var_9);
    // fr = fx - base                                                                         <L 60>
    var_11 = wp::sub(var_fx, var_10);
    // return wp.vec4(base, 0.5 * (1.5 - fr) * (1.5 - fr), 0.75 - (fr - 1.0) * (fr - 1.0), 0.5 * (fr - 0.5) * (fr - 0.5))       <L 61>
    var_14 = wp::sub(var_13, var_11);
    var_15 = wp::mul(var_12, var_14);
    var_17 = wp::sub(var_16, var_11);
    var_18 = wp::mul(var_15, var_17);
    var_21 = wp::sub(var_11, var_20);
    var_23 = wp::sub(var_11, var_22);
    var_24 = wp::mul(var_21, var_23);
    var_25 = wp::sub(var_19, var_24);
    var_28 = wp::sub(var_11, var_27);
    var_29 = wp::mul(var_26, var_28);
    var_31 = wp::sub(var_11, var_30);
    var_32 = wp::mul(var_29, var_31);
    var_33 = wp::vec_t<4, wp::float32>(var_10, var_18, var_25, var_32);
    return var_33;
}


// /work/main/src/matgns/mpm/kernels.py:64
static wp::vec_t<3, wp::float32> shape_grads_0(
    wp::float32 var_fx,
    wp::int32 var_shape)
{
    //---------
    // primal vars
    const wp::int32 var_0 = 0;
    bool var_1;
    const wp::float32 var_2 = -1.0;
    const wp::float32 var_3 = 1.0;
    const wp::float32 var_4 = 0.0;
    wp::vec_t<3, wp::float32> var_5;
    const wp::float32 var_6 = 0.5;
    wp::float32 var_7;
    wp::float32 var_8;
    wp::float32 var_9;
    const wp::float32 var_10 = 1.5;
    wp::float32 var_11;
    const wp::float32 var_12 = -2.0;
    const wp::float32 var_13 = 1.0;
    wp::float32 var_14;
    wp::float32 var_15;
    const wp::float32 var_16 = 0.5;
    wp::float32 var_17;
    wp::vec_t<3, wp::float32> var_18;
    //---------
    // forward
    // def shape_grads(fx: float, shape: int) -> wp.vec3:                                     <L 65>
    // if shape == LINEAR:                                                                    <L 67>
    var_1 = (var_shape == var_0);
    if (var_1) {
        // return wp.vec3(-1.0, 1.0, 0.0)                                                     <L 68>
        var_5 = wp::vec_t<3, wp::float32>(var_2, var_3, var_4);
        return var_5;
    }
    // base = wp.floor(fx - 0.5)                                                              <L 69>
    var_7 = wp::sub(var_fx, var_6);
    var_8 = wp::floor(var_7);
    // fr = fx - base                                                                         <L 70>
    var_9 = wp::sub(var_fx, var_8);
    // return wp.vec3(fr - 1.5, -2.0 * (fr - 1.0), fr - 0.5)                                  <L 71>
    var_11 = wp::sub(var_9, var_10);
    var_14 = wp::sub(var_9, var_13);
    var_15 = wp::mul(var_12, var_14);
    var_17 = wp::sub(var_9, var_16);
    var_18 = wp::vec_t<3, wp::float32>(var_11, var_15, var_17);
    return var_18;
}


// /work/main/src/matgns/mpm/kernels.py:74
static wp::int32 node_index_0(
    wp::int32 var_scene,
    wp::int32 var_i,
    wp::int32 var_j,
    GridSpec_2badfcc9 var_grid)
{
    //---------
    // primal vars
    wp::int32* var_0;
    wp::int32 var_1;
    wp::int32 var_2;
    wp::int32 var_3;
    wp::int32* var_4;
    wp::int32 var_5;
    wp::int32 var_6;
    wp::int32 var_7;
    //---------
    // forward
    // def node_index(scene: int, i: int, j: int, grid: GridSpec) -> int:                     <L 75>
    // return (scene * grid.nx + i) * grid.ny + j                                             <L 76>
    var_0 = &((var_grid).nx);
    var_2 = wp::load(var_0);
    var_1 = wp::mul(var_scene, var_2);
    var_3 = wp::add(var_1, var_i);
    var_4 = &((var_grid).ny);
    var_6 = wp::load(var_4);
    var_5 = wp::mul(var_3, var_6);
    var_7 = wp::add(var_5, var_j);
    return var_7;
}


// /work/main/src/matgns/mpm/return_mapping.py:80
static wp::vec_t<3, wp::float64> sort_desc_0(
    wp::vec_t<3, wp::float64> var_s)
{
    //---------
    // primal vars
    const wp::int32 var_0 = 0;
    wp::float64 var_1;
    const wp::int32 var_2 = 1;
    wp::float64 var_3;
    const wp::int32 var_4 = 2;
    wp::float64 var_5;
    bool var_6;
    wp::float64 var_7;
    wp::float64 var_8;
    wp::float64 var_9;
    wp::float64 var_10;
    wp::float64 var_11;
    bool var_12;
    wp::float64 var_13;
    wp::float64 var_14;
    wp::float64 var_15;
    wp::float64 var_16;
    wp::float64 var_17;
    wp::float64 var_18;
    bool var_19;
    wp::float64 var_20;
    wp::float64 var_21;
    wp::float64 var_22;
    wp::float64 var_23;
    wp::float64 var_24;
    wp::float64 var_25;
    wp::vec_t<3, wp::float64> var_26;
    //---------
    // forward
    // def sort_desc(s: wp.vec3d) -> wp.vec3d:                                                <L 81>
    // a = s[0]                                                                               <L 82>
    var_1 = wp::extract(var_s, var_0);
    // b = s[1]                                                                               <L 83>
    var_3 = wp::extract(var_s, var_2);
    // c = s[2]                                                                               <L 84>
    var_5 = wp::extract(var_s, var_4);
    // if a < b:                                                                              <L 85>
    var_6 = (var_1 < var_3);
    if (var_6) {
        // tmp = a                                                                            <L 86>
        var_7 = wp::copy(var_1);
        // a = b                                                                              <L 87>
        var_8 = wp::copy(var_3);
        // b = tmp                                                                            <L 88>
        var_9 = wp::copy(var_7);
    }
    var_10 = wp::where(var_6, var_8, var_1);
    var_11 = wp::where(var_6, var_9, var_3);
    // if b < c:                                                                              <L 89>
    var_12 = (var_11 < var_5);
    if (var_12) {
        // tmp = b                                                                            <L 90>
        var_13 = wp::copy(var_11);
        // b = c                                                                              <L 91>
        var_14 = wp::copy(var_5);
        // c = tmp                                                                            <L 92>
        var_15 = wp::copy(var_13);
    }
    var_16 = wp::where(var_12, var_14, var_11);
    var_17 = wp::where(var_12, var_15, var_5);
    var_18 = wp::where(var_12, var_13, var_7);
    // if a < b:                                                                              <L 93>
    var_19 = (var_10 < var_16);
    if (var_19) {
        // tmp = a                                                                            <L 94>
        var_20 = wp::copy(var_10);
        // a = b                                                                              <L 95>
        var_21 = wp::copy(var_16);
        // b = tmp                                                                            <L 96>
        var_22 = wp::copy(var_20);
    }
    var_23 = wp::where(var_19, var_21, var_10);
    var_24 = wp::where(var_19, var_22, var_16);
    var_25 = wp::where(var_19, var_20, var_18);
    // return wp.vec3d(a, b, c)                                                               <L 97>
    var_26 = wp::vec_t<3, wp::float64>(var_23, var_24, var_17);
    return var_26;
}


// /work/main/src/matgns/mpm/return_mapping.py:100
static wp::float64 yield_value_0(
    wp::vec_t<3, wp::float64> var_s,
    wp::float64 var_sin_phi,
    wp::float64 var_k_mc,
    wp::float64 var_t)
{
    //---------
    // primal vars
    wp::vec_t<3, wp::float64> var_0;
    const wp::int32 var_1 = 0;
    wp::float64 var_2;
    const wp::int32 var_3 = 2;
    wp::float64 var_4;
    wp::float64 var_5;
    const wp::int32 var_6 = 0;
    wp::float64 var_7;
    const wp::int32 var_8 = 2;
    wp::float64 var_9;
    wp::float64 var_10;
    wp::float64 var_11;
    wp::float64 var_12;
    wp::float64 var_13;
    const wp::int32 var_14 = 0;
    wp::float64 var_15;
    wp::float64 var_16;
    wp::float64 var_17;
    //---------
    // forward
    // def yield_value(s: wp.vec3d, sin_phi: wp.float64, k_mc: wp.float64, t: wp.float64) -> wp.float64:       <L 101>
    // q = sort_desc(s)                                                                       <L 103>
    var_0 = sort_desc_0(var_s);
    // f_mc = (q[0] - q[2]) + (q[0] + q[2]) * sin_phi - k_mc                                  <L 104>
    var_2 = wp::extract(var_0, var_1);
    var_4 = wp::extract(var_0, var_3);
    var_5 = wp::sub(var_2, var_4);
    var_7 = wp::extract(var_0, var_6);
    var_9 = wp::extract(var_0, var_8);
    var_10 = wp::add(var_7, var_9);
    var_11 = wp::mul(var_10, var_sin_phi);
    var_12 = wp::add(var_5, var_11);
    var_13 = wp::sub(var_12, var_k_mc);
    // f_t = q[0] - t                                                                         <L 105>
    var_15 = wp::extract(var_0, var_14);
    var_16 = wp::sub(var_15, var_t);
    // return wp.max(f_mc, f_t)                                                               <L 106>
    var_17 = wp::max(var_13, var_16);
    return var_17;
}


// /work/main/src/matgns/mpm/return_mapping.py:48
static wp::vec_t<3, wp::float64> plane_normal_0(
    wp::int32 var_i,
    wp::float64 var_s)
{
    //---------
    // primal vars
    wp::float64 var_0;
    wp::float64 var_1;
    const wp::int32 var_2 = 0;
    bool var_3;
    wp::float64 var_4;
    wp::float64 var_5;
    wp::float64 var_6;
    wp::vec_t<3, wp::float64> var_7;
    const wp::int32 var_8 = 1;
    bool var_9;
    wp::float64 var_10;
    wp::float64 var_11;
    wp::float64 var_12;
    wp::vec_t<3, wp::float64> var_13;
    const wp::int32 var_14 = 2;
    bool var_15;
    wp::float64 var_16;
    wp::float64 var_17;
    wp::float64 var_18;
    wp::vec_t<3, wp::float64> var_19;
    const wp::int32 var_20 = 3;
    bool var_21;
    wp::vec_t<3, wp::float64> var_22;
    const wp::int32 var_23 = 4;
    bool var_24;
    wp::vec_t<3, wp::float64> var_25;
    wp::vec_t<3, wp::float64> var_26;
    //---------
    // forward
    // def plane_normal(i: int, s: wp.float64) -> wp.vec3d:                                   <L 49>
    // one = wp.float64(1.0)                                                                  <L 51>
    var_0 = 1.0;
    // zero = wp.float64(0.0)                                                                 <L 52>
    var_1 = 0.0;
    // if i == 0:                                                                             <L 53>
    var_3 = (var_i == var_2);
    if (var_3) {
        // return wp.vec3d(one + s, zero, -(one - s))                                         <L 54>
        var_4 = wp::add(var_0, var_s);
        var_5 = wp::sub(var_0, var_s);
        var_6 = wp::neg(var_5);
        var_7 = wp::vec_t<3, wp::float64>(var_4, var_1, var_6);
        return var_7;
    }
    // if i == 1:                                                                             <L 55>
    var_9 = (var_i == var_8);
    if (var_9) {
        // return wp.vec3d(one + s, -(one - s), zero)                                         <L 56>
        var_10 = wp::add(var_0, var_s);
        var_11 = wp::sub(var_0, var_s);
        var_12 = wp::neg(var_11);
        var_13 = wp::vec_t<3, wp::float64>(var_10, var_12, var_1);
        return var_13;
    }
    // if i == 2:                                                                             <L 57>
    var_15 = (var_i == var_14);
    if (var_15) {
        // return wp.vec3d(zero, one + s, -(one - s))                                         <L 58>
        var_16 = wp::add(var_0, var_s);
        var_17 = wp::sub(var_0, var_s);
        var_18 = wp::neg(var_17);
        var_19 = wp::vec_t<3, wp::float64>(var_1, var_16, var_18);
        return var_19;
    }
    // if i == 3:                                                                             <L 59>
    var_21 = (var_i == var_20);
    if (var_21) {
        // return wp.vec3d(one, zero, zero)                                                   <L 60>
        var_22 = wp::vec_t<3, wp::float64>(var_0, var_1, var_1);
        return var_22;
    }
    // if i == 4:                                                                             <L 61>
    var_24 = (var_i == var_23);
    if (var_24) {
        // return wp.vec3d(zero, one, zero)                                                   <L 62>
        var_25 = wp::vec_t<3, wp::float64>(var_1, var_0, var_1);
        return var_25;
    }
    // return wp.vec3d(zero, zero, one)                                                       <L 63>
    var_26 = wp::vec_t<3, wp::float64>(var_1, var_1, var_0);
    return var_26;
}


// /work/main/src/matgns/mpm/return_mapping.py:66
static wp::float64 plane_limit_0(
    wp::int32 var_i,
    wp::float64 var_k_mc,
    wp::float64 var_t)
{
    //---------
    // primal vars
    const wp::int32 var_0 = 3;
    bool var_1;
    //---------
    // forward
    // def plane_limit(i: int, k_mc: wp.float64, t: wp.float64) -> wp.float64:                <L 67>
    // if i < 3:                                                                              <L 68>
    var_1 = (var_i < var_0);
    if (var_1) {
        // return k_mc                                                                        <L 69>
        return var_k_mc;
    }
    // return t                                                                               <L 70>
    return var_t;
}


// /work/main/src/matgns/mpm/return_mapping.py:181
static wp::int32 violated_planes_0(
    wp::vec_t<3, wp::float64> var_s,
    wp::float64 var_sin_phi,
    wp::float64 var_k_mc,
    wp::float64 var_t)
{
    //---------
    // primal vars
    const wp::int32 var_0 = 0;
    const wp::int32 var_1 = 0;
    wp::vec_t<3, wp::float64> var_2;
    wp::float64 var_3;
    wp::float64 var_4;
    wp::float64 var_5;
    wp::float64 var_6;
    bool var_7;
    const wp::int32 var_8 = 1;
    wp::int32 var_9;
    wp::int32 var_10;
    wp::int32 var_11;
    const wp::int32 var_12 = 1;
    wp::vec_t<3, wp::float64> var_13;
    wp::float64 var_14;
    wp::float64 var_15;
    wp::float64 var_16;
    wp::float64 var_17;
    bool var_18;
    const wp::int32 var_19 = 1;
    wp::int32 var_20;
    wp::int32 var_21;
    wp::int32 var_22;
    const wp::int32 var_23 = 2;
    wp::vec_t<3, wp::float64> var_24;
    wp::float64 var_25;
    wp::float64 var_26;
    wp::float64 var_27;
    wp::float64 var_28;
    bool var_29;
    const wp::int32 var_30 = 1;
    wp::int32 var_31;
    wp::int32 var_32;
    wp::int32 var_33;
    const wp::int32 var_34 = 3;
    wp::vec_t<3, wp::float64> var_35;
    wp::float64 var_36;
    wp::float64 var_37;
    wp::float64 var_38;
    wp::float64 var_39;
    bool var_40;
    const wp::int32 var_41 = 1;
    wp::int32 var_42;
    wp::int32 var_43;
    wp::int32 var_44;
    const wp::int32 var_45 = 4;
    wp::vec_t<3, wp::float64> var_46;
    wp::float64 var_47;
    wp::float64 var_48;
    wp::float64 var_49;
    wp::float64 var_50;
    bool var_51;
    const wp::int32 var_52 = 1;
    wp::int32 var_53;
    wp::int32 var_54;
    wp::int32 var_55;
    const wp::int32 var_56 = 5;
    wp::vec_t<3, wp::float64> var_57;
    wp::float64 var_58;
    wp::float64 var_59;
    wp::float64 var_60;
    wp::float64 var_61;
    bool var_62;
    const wp::int32 var_63 = 1;
    wp::int32 var_64;
    wp::int32 var_65;
    wp::int32 var_66;
    //---------
    // forward
    // def violated_planes(s: wp.vec3d, sin_phi: wp.float64, k_mc: wp.float64, t: wp.float64) -> int:       <L 182>
    // mask = 0                                                                               <L 184>
    // for i in range(6):                                                                     <L 185>
    // if wp.dot(plane_normal(i, sin_phi), s) - plane_limit(i, k_mc, t) > wp.float64(0.0):       <L 186>
    var_2 = plane_normal_0(var_1, var_sin_phi);
    var_3 = wp::dot(var_2, var_s);
    var_4 = plane_limit_0(var_1, var_k_mc, var_t);
    var_5 = wp::sub(var_3, var_4);
    var_6 = 0.0;
    var_7 = (var_5 > var_6);
    if (var_7) {
        // mask = mask | (1 << i)                                                             <L 187>
        var_9 = wp::lshift(var_8, var_1);
        var_10 = wp::bit_or(var_0, var_9);
    }
    var_11 = wp::where(var_7, var_10, var_0);
    // if wp.dot(plane_normal(i, sin_phi), s) - plane_limit(i, k_mc, t) > wp.float64(0.0):       <L 186>
    var_13 = plane_normal_0(var_12, var_sin_phi);
    var_14 = wp::dot(var_13, var_s);
    var_15 = plane_limit_0(var_12, var_k_mc, var_t);
    var_16 = wp::sub(var_14, var_15);
    var_17 = 0.0;
    var_18 = (var_16 > var_17);
    if (var_18) {
        // mask = mask | (1 << i)                                                             <L 187>
        var_20 = wp::lshift(var_19, var_12);
        var_21 = wp::bit_or(var_11, var_20);
    }
    var_22 = wp::where(var_18, var_21, var_11);
    // if wp.dot(plane_normal(i, sin_phi), s) - plane_limit(i, k_mc, t) > wp.float64(0.0):       <L 186>
    var_24 = plane_normal_0(var_23, var_sin_phi);
    var_25 = wp::dot(var_24, var_s);
    var_26 = plane_limit_0(var_23, var_k_mc, var_t);
    var_27 = wp::sub(var_25, var_26);
    var_28 = 0.0;
    var_29 = (var_27 > var_28);
    if (var_29) {
        // mask = mask | (1 << i)                                                             <L 187>
        var_31 = wp::lshift(var_30, var_23);
        var_32 = wp::bit_or(var_22, var_31);
    }
    var_33 = wp::where(var_29, var_32, var_22);
    // if wp.dot(plane_normal(i, sin_phi), s) - plane_limit(i, k_mc, t) > wp.float64(0.0):       <L 186>
    var_35 = plane_normal_0(var_34, var_sin_phi);
    var_36 = wp::dot(var_35, var_s);
    var_37 = plane_limit_0(var_34, var_k_mc, var_t);
    var_38 = wp::sub(var_36, var_37);
    var_39 = 0.0;
    var_40 = (var_38 > var_39);
    if (var_40) {
        // mask = mask | (1 << i)                                                             <L 187>
        var_42 = wp::lshift(var_41, var_34);
        var_43 = wp::bit_or(var_33, var_42);
    }
    var_44 = wp::where(var_40, var_43, var_33);
    // if wp.dot(plane_normal(i, sin_phi), s) - plane_limit(i, k_mc, t) > wp.float64(0.0):       <L 186>
    var_46 = plane_normal_0(var_45, var_sin_phi);
    var_47 = wp::dot(var_46, var_s);
    var_48 = plane_limit_0(var_45, var_k_mc, var_t);
    var_49 = wp::sub(var_47, var_48);
    var_50 = 0.0;
    var_51 = (var_49 > var_50);
    if (var_51) {
        // mask = mask | (1 << i)                                                             <L 187>
        var_53 = wp::lshift(var_52, var_45);
        var_54 = wp::bit_or(var_44, var_53);
    }
    var_55 = wp::where(var_51, var_54, var_44);
    // if wp.dot(plane_normal(i, sin_phi), s) - plane_limit(i, k_mc, t) > wp.float64(0.0):       <L 186>
    var_57 = plane_normal_0(var_56, var_sin_phi);
    var_58 = wp::dot(var_57, var_s);
    var_59 = plane_limit_0(var_56, var_k_mc, var_t);
    var_60 = wp::sub(var_58, var_59);
    var_61 = 0.0;
    var_62 = (var_60 > var_61);
    if (var_62) {
        // mask = mask | (1 << i)                                                             <L 187>
        var_64 = wp::lshift(var_63, var_56);
        var_65 = wp::bit_or(var_55, var_64);
    }
    var_66 = wp::where(var_62, var_65, var_55);
    // return mask                                                                            <L 188>
    return var_66;
}


// /work/main/src/matgns/mpm/return_mapping.py:73
static wp::vec_t<3, wp::float64> elastic_direction_0(
    wp::vec_t<3, wp::float64> var_g,
    wp::float64 var_lam_over_2g)
{
    //---------
    // primal vars
    const wp::int32 var_0 = 0;
    wp::float64 var_1;
    const wp::int32 var_2 = 1;
    wp::float64 var_3;
    wp::float64 var_4;
    const wp::int32 var_5 = 2;
    wp::float64 var_6;
    wp::float64 var_7;
    wp::float64 var_8;
    wp::vec_t<3, wp::float64> var_9;
    wp::vec_t<3, wp::float64> var_10;
    //---------
    // forward
    // def elastic_direction(g: wp.vec3d, lam_over_2g: wp.float64) -> wp.vec3d:               <L 74>
    // tr = lam_over_2g * (g[0] + g[1] + g[2])                                                <L 76>
    var_1 = wp::extract(var_g, var_0);
    var_3 = wp::extract(var_g, var_2);
    var_4 = wp::add(var_1, var_3);
    var_6 = wp::extract(var_g, var_5);
    var_7 = wp::add(var_4, var_6);
    var_8 = wp::mul(var_lam_over_2g, var_7);
    // return g + wp.vec3d(tr, tr, tr)                                                        <L 77>
    var_9 = wp::vec_t<3, wp::float64>(var_8, var_8, var_8);
    var_10 = wp::add(var_g, var_9);
    return var_10;
}


// /work/main/src/matgns/mpm/return_mapping.py:109
static ReturnResult_9c597d10 try_active_set_0(
    wp::vec_t<3, wp::float64> var_s_tr,
    wp::int32 var_a,
    wp::int32 var_b,
    wp::int32 var_c,
    wp::int32 var_k,
    wp::float64 var_sin_phi,
    wp::float64 var_sin_psi,
    wp::float64 var_k_mc,
    wp::float64 var_t,
    wp::float64 var_lam_over_2g,
    wp::float64 var_scale)
{
    //---------
    // primal vars
    wp::float64 var_0;
    wp::float64 var_1;
    ReturnResult_9c597d10 var_2;
    wp::vec_t<3, wp::float64> var_3;
    const wp::int32 var_4 = -1;
    wp::vec_t<3, wp::float64> var_5;
    wp::vec_t<3, wp::float64> var_6;
    wp::vec_t<3, wp::float64> var_7;
    wp::vec_t<3, wp::float64> var_8;
    wp::vec_t<3, wp::float64> var_9;
    wp::vec_t<3, wp::float64> var_10;
    wp::vec_t<3, wp::float64> var_11;
    wp::vec_t<3, wp::float64> var_12;
    wp::vec_t<3, wp::float64> var_13;
    wp::float64 var_14;
    wp::float64 var_15;
    wp::float64 var_16;
    wp::float64 var_17;
    wp::float64 var_18;
    wp::float64 var_19;
    wp::float64 var_20;
    wp::float64 var_21;
    wp::float64 var_22;
    wp::float64 var_23;
    wp::float64 var_24;
    wp::float64 var_25;
    wp::vec_t<3, wp::float64> var_26;
    const wp::int32 var_27 = 1;
    bool var_28;
    wp::float64 var_29;
    bool var_30;
    wp::float64 var_31;
    wp::vec_t<3, wp::float64> var_32;
    const wp::int32 var_33 = 2;
    bool var_34;
    wp::float64 var_35;
    wp::float64 var_36;
    wp::float64 var_37;
    wp::float64 var_38;
    wp::float64 var_39;
    wp::float64 var_40;
    wp::float64 var_41;
    wp::float64 var_42;
    bool var_43;
    wp::float64 var_44;
    wp::float64 var_45;
    wp::float64 var_46;
    wp::float64 var_47;
    wp::float64 var_48;
    wp::float64 var_49;
    wp::float64 var_50;
    wp::float64 var_51;
    wp::vec_t<3, wp::float64> var_52;
    wp::float64 var_53;
    wp::float64 var_54;
    wp::float64 var_55;
    wp::float64 var_56;
    wp::float64 var_57;
    wp::float64 var_58;
    wp::float64 var_59;
    wp::float64 var_60;
    wp::float64 var_61;
    wp::mat_t<3, 3, wp::float64> var_62;
    wp::float64 var_63;
    wp::float64 var_64;
    bool var_65;
    wp::mat_t<3, 3, wp::float64> var_66;
    wp::vec_t<3, wp::float64> var_67;
    wp::vec_t<3, wp::float64> var_68;
    wp::vec_t<3, wp::float64> var_69;
    wp::vec_t<3, wp::float64> var_70;
    wp::float64 var_71;
    const wp::float32 var_72 = 1e-06;
    wp::float64 var_73;
    bool var_74;
    const wp::int32 var_75 = 0;
    wp::float64 var_76;
    bool var_77;
    const wp::int32 var_78 = 1;
    wp::float64 var_79;
    bool var_80;
    const wp::int32 var_81 = 2;
    wp::float64 var_82;
    bool var_83;
    const wp::int32 var_84 = 0;
    wp::float64 var_85;
    wp::vec_t<3, wp::float64> var_86;
    const wp::int32 var_87 = 1;
    wp::float64 var_88;
    wp::vec_t<3, wp::float64> var_89;
    wp::vec_t<3, wp::float64> var_90;
    const wp::int32 var_91 = 2;
    wp::float64 var_92;
    wp::vec_t<3, wp::float64> var_93;
    wp::vec_t<3, wp::float64> var_94;
    wp::vec_t<3, wp::float64> var_95;
    wp::vec_t<3, wp::float64> var_96;
    wp::float64 var_97;
    wp::float64 var_98;
    wp::float64 var_99;
    bool var_100;
    const wp::int32 var_101 = 1;
    wp::int32 var_102;
    const wp::int32 var_103 = 1;
    bool var_104;
    const wp::int32 var_105 = 1;
    wp::int32 var_106;
    wp::int32 var_107;
    wp::int32 var_108;
    const wp::int32 var_109 = 2;
    bool var_110;
    const wp::int32 var_111 = 1;
    wp::int32 var_112;
    wp::int32 var_113;
    wp::int32 var_114;
    wp::vec_t<3, wp::float64> var_115;
    //---------
    // forward
    // def try_active_set(                                                                    <L 110>
    // zero = wp.float64(0.0)                                                                 <L 124>
    var_0 = 0.0;
    // tiny = wp.float64(1.0e-12)                                                             <L 125>
    var_1 = 1e-12;
    // res = ReturnResult()                                                                   <L 126>
    var_2 = ReturnResult_9c597d10();
    // res.stress = s_tr                                                                      <L 127>
    var_2.stress = var_s_tr;
    // res.dlam = wp.vec3d(zero, zero, zero)                                                  <L 128>
    var_3 = wp::vec_t<3, wp::float64>(var_0, var_0, var_0);
    var_2.dlam = var_3;
    // res.active = FALLBACK                                                                  <L 129>
    var_2.active = var_4;
    // n_a = plane_normal(a, sin_phi)                                                         <L 130>
    var_5 = plane_normal_0(var_a, var_sin_phi);
    // n_b = plane_normal(b, sin_phi)                                                         <L 131>
    var_6 = plane_normal_0(var_b, var_sin_phi);
    // n_c = plane_normal(c, sin_phi)                                                         <L 132>
    var_7 = plane_normal_0(var_c, var_sin_phi);
    // e_a = elastic_direction(plane_normal(a, sin_psi), lam_over_2g)                         <L 134>
    var_8 = plane_normal_0(var_a, var_sin_psi);
    var_9 = elastic_direction_0(var_8, var_lam_over_2g);
    // e_b = elastic_direction(plane_normal(b, sin_psi), lam_over_2g)                         <L 135>
    var_10 = plane_normal_0(var_b, var_sin_psi);
    var_11 = elastic_direction_0(var_10, var_lam_over_2g);
    // e_c = elastic_direction(plane_normal(c, sin_psi), lam_over_2g)                         <L 136>
    var_12 = plane_normal_0(var_c, var_sin_psi);
    var_13 = elastic_direction_0(var_12, var_lam_over_2g);
    // r_a = (wp.dot(n_a, s_tr) - plane_limit(a, k_mc, t)) / scale                            <L 137>
    var_14 = wp::dot(var_5, var_s_tr);
    var_15 = plane_limit_0(var_a, var_k_mc, var_t);
    var_16 = wp::sub(var_14, var_15);
    var_17 = wp::div(var_16, var_scale);
    // r_b = (wp.dot(n_b, s_tr) - plane_limit(b, k_mc, t)) / scale                            <L 138>
    var_18 = wp::dot(var_6, var_s_tr);
    var_19 = plane_limit_0(var_b, var_k_mc, var_t);
    var_20 = wp::sub(var_18, var_19);
    var_21 = wp::div(var_20, var_scale);
    // r_c = (wp.dot(n_c, s_tr) - plane_limit(c, k_mc, t)) / scale                            <L 139>
    var_22 = wp::dot(var_7, var_s_tr);
    var_23 = plane_limit_0(var_c, var_k_mc, var_t);
    var_24 = wp::sub(var_22, var_23);
    var_25 = wp::div(var_24, var_scale);
    // dl = wp.vec3d(zero, zero, zero)                                                        <L 140>
    var_26 = wp::vec_t<3, wp::float64>(var_0, var_0, var_0);
    // if k == 1:                                                                             <L 141>
    var_28 = (var_k == var_27);
    if (var_28) {
        // m11 = wp.dot(n_a, e_a)                                                             <L 142>
        var_29 = wp::dot(var_5, var_9);
        // if m11 < tiny:                                                                     <L 143>
        var_30 = (var_29 < var_1);
        if (var_30) {
            // return res                                                                     <L 144>
            return var_2;
        }
        // dl = wp.vec3d(r_a / m11, zero, zero)                                               <L 145>
        var_31 = wp::div(var_17, var_29);
        var_32 = wp::vec_t<3, wp::float64>(var_31, var_0, var_0);
    }
    if (!var_28) {
        // elif k == 2:                                                                       <L 146>
        var_34 = (var_k == var_33);
        if (var_34) {
            // m11 = wp.dot(n_a, e_a)                                                         <L 147>
            var_35 = wp::dot(var_5, var_9);
            // m12 = wp.dot(n_a, e_b)                                                         <L 148>
            var_36 = wp::dot(var_5, var_11);
            // m21 = wp.dot(n_b, e_a)                                                         <L 149>
            var_37 = wp::dot(var_6, var_9);
            // m22 = wp.dot(n_b, e_b)                                                         <L 150>
            var_38 = wp::dot(var_6, var_11);
            // det2 = m11 * m22 - m12 * m21                                                   <L 151>
            var_39 = wp::mul(var_35, var_38);
            var_40 = wp::mul(var_36, var_37);
            var_41 = wp::sub(var_39, var_40);
            // if wp.abs(det2) < tiny:                                                        <L 152>
            var_42 = wp::abs(var_41);
            var_43 = (var_42 < var_1);
            if (var_43) {
                // return res                                                                 <L 153>
                return var_2;
            }
            // dl = wp.vec3d((m22 * r_a - m12 * r_b) / det2, (m11 * r_b - m21 * r_a) / det2, zero)       <L 154>
            var_44 = wp::mul(var_38, var_17);
            var_45 = wp::mul(var_36, var_21);
            var_46 = wp::sub(var_44, var_45);
            var_47 = wp::div(var_46, var_41);
            var_48 = wp::mul(var_35, var_21);
            var_49 = wp::mul(var_37, var_17);
            var_50 = wp::sub(var_48, var_49);
            var_51 = wp::div(var_50, var_41);
            var_52 = wp::vec_t<3, wp::float64>(var_47, var_51, var_0);
        }
        if (!var_34) {
            // m = wp.mat33d(                                                                 <L 156>
            // wp.dot(n_a, e_a), wp.dot(n_a, e_b), wp.dot(n_a, e_c),                          <L 157>
            var_53 = wp::dot(var_5, var_9);
            var_54 = wp::dot(var_5, var_11);
            var_55 = wp::dot(var_5, var_13);
            // wp.dot(n_b, e_a), wp.dot(n_b, e_b), wp.dot(n_b, e_c),                          <L 158>
            var_56 = wp::dot(var_6, var_9);
            var_57 = wp::dot(var_6, var_11);
            var_58 = wp::dot(var_6, var_13);
            // wp.dot(n_c, e_a), wp.dot(n_c, e_b), wp.dot(n_c, e_c),                          <L 159>
            var_59 = wp::dot(var_7, var_9);
            var_60 = wp::dot(var_7, var_11);
            var_61 = wp::dot(var_7, var_13);
            var_62 = wp::mat_t<3, 3, wp::float64>(var_53, var_54, var_55, var_56, var_57, var_58, var_59, var_60, var_61);
            // if wp.abs(wp.determinant(m)) < tiny:                                           <L 161>
            var_63 = wp::determinant(var_62);
            var_64 = wp::abs(var_63);
            var_65 = (var_64 < var_1);
            if (var_65) {
                // return res                                                                 <L 162>
                return var_2;
            }
            // dl = wp.inverse(m) * wp.vec3d(r_a, r_b, r_c)                                   <L 163>
            var_66 = wp::inverse(var_62);
            var_67 = wp::vec_t<3, wp::float64>(var_17, var_21, var_25);
            var_68 = wp::mul(var_66, var_67);
        }
        var_69 = wp::where(var_34, var_52, var_68);
    }
    var_70 = wp::where(var_28, var_32, var_69);
    var_71 = wp::where(var_28, var_29, var_35);
    // neg = wp.float64(-MULTIPLIER_TOL)                                                      <L 164>
    var_73 = -1e-06;
    // if dl[0] < neg or dl[1] < neg or dl[2] < neg:                                          <L 165>
    var_76 = wp::extract(var_70, var_75);
    var_77 = (var_76 < var_73);
    var_74 = var_77;
    if (!var_74) {
        var_79 = wp::extract(var_70, var_78);
        var_80 = (var_79 < var_73);
        var_74 = var_74 || var_80;
    }
    if (!var_74) {
        var_82 = wp::extract(var_70, var_81);
        var_83 = (var_82 < var_73);
        var_74 = var_74 || var_83;
    }
    if (var_74) {
        // return res                                                                         <L 166>
        return var_2;
    }
    // s_new = s_tr - scale * (dl[0] * e_a + dl[1] * e_b + dl[2] * e_c)                       <L 167>
    var_85 = wp::extract(var_70, var_84);
    var_86 = wp::mul(var_85, var_9);
    var_88 = wp::extract(var_70, var_87);
    var_89 = wp::mul(var_88, var_11);
    var_90 = wp::add(var_86, var_89);
    var_92 = wp::extract(var_70, var_91);
    var_93 = wp::mul(var_92, var_13);
    var_94 = wp::add(var_90, var_93);
    var_95 = wp::mul(var_scale, var_94);
    var_96 = wp::sub(var_s_tr, var_95);
    // if yield_value(s_new, sin_phi, k_mc, t) > wp.float64(YIELD_TOL) * scale:               <L 168>
    var_97 = yield_value_0(var_96, var_sin_phi, var_k_mc, var_t);
    var_98 = 1e-05;
    var_99 = wp::mul(var_98, var_scale);
    var_100 = (var_97 > var_99);
    if (var_100) {
        // return res                                                                         <L 169>
        return var_2;
    }
    // mask = 1 << a                                                                          <L 170>
    var_102 = wp::lshift(var_101, var_a);
    // if k > 1:                                                                              <L 171>
    var_104 = (var_k > var_103);
    if (var_104) {
        // mask = mask | (1 << b)                                                             <L 172>
        var_106 = wp::lshift(var_105, var_b);
        var_107 = wp::bit_or(var_102, var_106);
    }
    var_108 = wp::where(var_104, var_107, var_102);
    // if k > 2:                                                                              <L 173>
    var_110 = (var_k > var_109);
    if (var_110) {
        // mask = mask | (1 << c)                                                             <L 174>
        var_112 = wp::lshift(var_111, var_c);
        var_113 = wp::bit_or(var_108, var_112);
    }
    var_114 = wp::where(var_110, var_113, var_108);
    // res.stress = s_new                                                                     <L 175>
    var_2.stress = var_96;
    // res.dlam = dl * scale                                                                  <L 176>
    var_115 = wp::mul(var_70, var_scale);
    var_2.dlam = var_115;
    // res.active = mask                                                                      <L 177>
    var_2.active = var_114;
    // return res                                                                             <L 178>
    return var_2;
}


// /work/main/src/matgns/mpm/return_mapping.py:191
static ReturnResult_9c597d10 mohr_coulomb_return_0(
    wp::vec_t<3, wp::float64> var_s_tr,
    wp::float64 var_sin_phi,
    wp::float64 var_sin_psi,
    wp::float64 var_k_mc,
    wp::float64 var_t,
    wp::float64 var_lam_over_2g)
{
    //---------
    // primal vars
    wp::float64 var_0;
    const wp::int32 var_1 = 0;
    wp::float64 var_2;
    wp::float64 var_3;
    const wp::int32 var_4 = 2;
    wp::float64 var_5;
    wp::float64 var_6;
    wp::float64 var_7;
    wp::float64 var_8;
    wp::float64 var_9;
    wp::float64 var_10;
    ReturnResult_9c597d10 var_11;
    wp::float64 var_12;
    wp::float64 var_13;
    wp::float64 var_14;
    wp::vec_t<3, wp::float64> var_15;
    const wp::int32 var_16 = 0;
    wp::float64 var_17;
    wp::float64 var_18;
    wp::float64 var_19;
    bool var_20;
    wp::int32 var_21;
    const wp::int32 var_22 = 0;
    wp::int32 var_23;
    const wp::int32 var_24 = 1;
    wp::int32 var_25;
    const wp::int32 var_26 = 1;
    bool var_27;
    const wp::int32 var_28 = 1;
    ReturnResult_9c597d10 var_29;
    wp::int32* var_30;
    const wp::int32 var_31 = 0;
    bool var_32;
    wp::int32 var_33;
    ReturnResult_9c597d10 var_34;
    const wp::int32 var_35 = 1;
    wp::int32 var_36;
    const wp::int32 var_37 = 1;
    wp::int32 var_38;
    const wp::int32 var_39 = 1;
    bool var_40;
    const wp::int32 var_41 = 1;
    ReturnResult_9c597d10 var_42;
    wp::int32* var_43;
    const wp::int32 var_44 = 0;
    bool var_45;
    wp::int32 var_46;
    ReturnResult_9c597d10 var_47;
    const wp::int32 var_48 = 2;
    wp::int32 var_49;
    const wp::int32 var_50 = 1;
    wp::int32 var_51;
    const wp::int32 var_52 = 1;
    bool var_53;
    const wp::int32 var_54 = 1;
    ReturnResult_9c597d10 var_55;
    wp::int32* var_56;
    const wp::int32 var_57 = 0;
    bool var_58;
    wp::int32 var_59;
    ReturnResult_9c597d10 var_60;
    const wp::int32 var_61 = 3;
    wp::int32 var_62;
    const wp::int32 var_63 = 1;
    wp::int32 var_64;
    const wp::int32 var_65 = 1;
    bool var_66;
    const wp::int32 var_67 = 1;
    ReturnResult_9c597d10 var_68;
    wp::int32* var_69;
    const wp::int32 var_70 = 0;
    bool var_71;
    wp::int32 var_72;
    ReturnResult_9c597d10 var_73;
    const wp::int32 var_74 = 4;
    wp::int32 var_75;
    const wp::int32 var_76 = 1;
    wp::int32 var_77;
    const wp::int32 var_78 = 1;
    bool var_79;
    const wp::int32 var_80 = 1;
    ReturnResult_9c597d10 var_81;
    wp::int32* var_82;
    const wp::int32 var_83 = 0;
    bool var_84;
    wp::int32 var_85;
    ReturnResult_9c597d10 var_86;
    const wp::int32 var_87 = 5;
    wp::int32 var_88;
    const wp::int32 var_89 = 1;
    wp::int32 var_90;
    const wp::int32 var_91 = 1;
    bool var_92;
    const wp::int32 var_93 = 1;
    ReturnResult_9c597d10 var_94;
    wp::int32* var_95;
    const wp::int32 var_96 = 0;
    bool var_97;
    wp::int32 var_98;
    ReturnResult_9c597d10 var_99;
    const wp::int32 var_100 = 0;
    const wp::int32 var_101 = 1;
    wp::int32 var_102;
    const wp::int32 var_103 = 6;
    wp::range_t var_104;
    wp::int32 var_105;
    const wp::int32 var_106 = 1;
    wp::int32 var_107;
    const wp::int32 var_108 = 1;
    wp::int32 var_109;
    wp::int32 var_110;
    wp::int32 var_111;
    const wp::int32 var_112 = 0;
    bool var_113;
    const wp::int32 var_114 = 2;
    ReturnResult_9c597d10 var_115;
    wp::int32* var_116;
    const wp::int32 var_117 = 0;
    bool var_118;
    wp::int32 var_119;
    ReturnResult_9c597d10 var_120;
    const wp::int32 var_121 = 1;
    const wp::int32 var_122 = 1;
    wp::int32 var_123;
    const wp::int32 var_124 = 6;
    wp::range_t var_125;
    wp::int32 var_126;
    const wp::int32 var_127 = 1;
    wp::int32 var_128;
    const wp::int32 var_129 = 1;
    wp::int32 var_130;
    wp::int32 var_131;
    wp::int32 var_132;
    const wp::int32 var_133 = 0;
    bool var_134;
    const wp::int32 var_135 = 2;
    ReturnResult_9c597d10 var_136;
    wp::int32* var_137;
    const wp::int32 var_138 = 0;
    bool var_139;
    wp::int32 var_140;
    ReturnResult_9c597d10 var_141;
    const wp::int32 var_142 = 2;
    const wp::int32 var_143 = 1;
    wp::int32 var_144;
    const wp::int32 var_145 = 6;
    wp::range_t var_146;
    wp::int32 var_147;
    const wp::int32 var_148 = 1;
    wp::int32 var_149;
    const wp::int32 var_150 = 1;
    wp::int32 var_151;
    wp::int32 var_152;
    wp::int32 var_153;
    const wp::int32 var_154 = 0;
    bool var_155;
    const wp::int32 var_156 = 2;
    ReturnResult_9c597d10 var_157;
    wp::int32* var_158;
    const wp::int32 var_159 = 0;
    bool var_160;
    wp::int32 var_161;
    ReturnResult_9c597d10 var_162;
    const wp::int32 var_163 = 3;
    const wp::int32 var_164 = 1;
    wp::int32 var_165;
    const wp::int32 var_166 = 6;
    wp::range_t var_167;
    wp::int32 var_168;
    const wp::int32 var_169 = 1;
    wp::int32 var_170;
    const wp::int32 var_171 = 1;
    wp::int32 var_172;
    wp::int32 var_173;
    wp::int32 var_174;
    const wp::int32 var_175 = 0;
    bool var_176;
    const wp::int32 var_177 = 2;
    ReturnResult_9c597d10 var_178;
    wp::int32* var_179;
    const wp::int32 var_180 = 0;
    bool var_181;
    wp::int32 var_182;
    ReturnResult_9c597d10 var_183;
    const wp::int32 var_184 = 4;
    const wp::int32 var_185 = 1;
    wp::int32 var_186;
    const wp::int32 var_187 = 6;
    wp::range_t var_188;
    wp::int32 var_189;
    const wp::int32 var_190 = 1;
    wp::int32 var_191;
    const wp::int32 var_192 = 1;
    wp::int32 var_193;
    wp::int32 var_194;
    wp::int32 var_195;
    const wp::int32 var_196 = 0;
    bool var_197;
    const wp::int32 var_198 = 2;
    ReturnResult_9c597d10 var_199;
    wp::int32* var_200;
    const wp::int32 var_201 = 0;
    bool var_202;
    wp::int32 var_203;
    ReturnResult_9c597d10 var_204;
    const wp::int32 var_205 = 5;
    const wp::int32 var_206 = 1;
    wp::int32 var_207;
    const wp::int32 var_208 = 6;
    wp::range_t var_209;
    wp::int32 var_210;
    const wp::int32 var_211 = 1;
    wp::int32 var_212;
    const wp::int32 var_213 = 1;
    wp::int32 var_214;
    wp::int32 var_215;
    wp::int32 var_216;
    const wp::int32 var_217 = 0;
    bool var_218;
    const wp::int32 var_219 = 2;
    ReturnResult_9c597d10 var_220;
    wp::int32* var_221;
    const wp::int32 var_222 = 0;
    bool var_223;
    wp::int32 var_224;
    ReturnResult_9c597d10 var_225;
    const wp::int32 var_226 = 0;
    const wp::int32 var_227 = 1;
    wp::int32 var_228;
    const wp::int32 var_229 = 6;
    wp::range_t var_230;
    wp::int32 var_231;
    const wp::int32 var_232 = 1;
    wp::int32 var_233;
    const wp::int32 var_234 = 6;
    wp::range_t var_235;
    wp::int32 var_236;
    const wp::int32 var_237 = 1;
    wp::int32 var_238;
    const wp::int32 var_239 = 1;
    wp::int32 var_240;
    wp::int32 var_241;
    const wp::int32 var_242 = 1;
    wp::int32 var_243;
    wp::int32 var_244;
    wp::int32 var_245;
    const wp::int32 var_246 = 0;
    bool var_247;
    const wp::int32 var_248 = 3;
    ReturnResult_9c597d10 var_249;
    wp::int32* var_250;
    const wp::int32 var_251 = 0;
    bool var_252;
    wp::int32 var_253;
    ReturnResult_9c597d10 var_254;
    const wp::int32 var_255 = 1;
    const wp::int32 var_256 = 1;
    wp::int32 var_257;
    const wp::int32 var_258 = 6;
    wp::range_t var_259;
    wp::int32 var_260;
    const wp::int32 var_261 = 1;
    wp::int32 var_262;
    const wp::int32 var_263 = 6;
    wp::range_t var_264;
    wp::int32 var_265;
    const wp::int32 var_266 = 1;
    wp::int32 var_267;
    const wp::int32 var_268 = 1;
    wp::int32 var_269;
    wp::int32 var_270;
    const wp::int32 var_271 = 1;
    wp::int32 var_272;
    wp::int32 var_273;
    wp::int32 var_274;
    const wp::int32 var_275 = 0;
    bool var_276;
    const wp::int32 var_277 = 3;
    ReturnResult_9c597d10 var_278;
    wp::int32* var_279;
    const wp::int32 var_280 = 0;
    bool var_281;
    wp::int32 var_282;
    ReturnResult_9c597d10 var_283;
    const wp::int32 var_284 = 2;
    const wp::int32 var_285 = 1;
    wp::int32 var_286;
    const wp::int32 var_287 = 6;
    wp::range_t var_288;
    wp::int32 var_289;
    const wp::int32 var_290 = 1;
    wp::int32 var_291;
    const wp::int32 var_292 = 6;
    wp::range_t var_293;
    wp::int32 var_294;
    const wp::int32 var_295 = 1;
    wp::int32 var_296;
    const wp::int32 var_297 = 1;
    wp::int32 var_298;
    wp::int32 var_299;
    const wp::int32 var_300 = 1;
    wp::int32 var_301;
    wp::int32 var_302;
    wp::int32 var_303;
    const wp::int32 var_304 = 0;
    bool var_305;
    const wp::int32 var_306 = 3;
    ReturnResult_9c597d10 var_307;
    wp::int32* var_308;
    const wp::int32 var_309 = 0;
    bool var_310;
    wp::int32 var_311;
    ReturnResult_9c597d10 var_312;
    const wp::int32 var_313 = 3;
    const wp::int32 var_314 = 1;
    wp::int32 var_315;
    const wp::int32 var_316 = 6;
    wp::range_t var_317;
    wp::int32 var_318;
    const wp::int32 var_319 = 1;
    wp::int32 var_320;
    const wp::int32 var_321 = 6;
    wp::range_t var_322;
    wp::int32 var_323;
    const wp::int32 var_324 = 1;
    wp::int32 var_325;
    const wp::int32 var_326 = 1;
    wp::int32 var_327;
    wp::int32 var_328;
    const wp::int32 var_329 = 1;
    wp::int32 var_330;
    wp::int32 var_331;
    wp::int32 var_332;
    const wp::int32 var_333 = 0;
    bool var_334;
    const wp::int32 var_335 = 3;
    ReturnResult_9c597d10 var_336;
    wp::int32* var_337;
    const wp::int32 var_338 = 0;
    bool var_339;
    wp::int32 var_340;
    ReturnResult_9c597d10 var_341;
    const wp::int32 var_342 = 4;
    const wp::int32 var_343 = 1;
    wp::int32 var_344;
    const wp::int32 var_345 = 6;
    wp::range_t var_346;
    wp::int32 var_347;
    const wp::int32 var_348 = 1;
    wp::int32 var_349;
    const wp::int32 var_350 = 6;
    wp::range_t var_351;
    wp::int32 var_352;
    const wp::int32 var_353 = 1;
    wp::int32 var_354;
    const wp::int32 var_355 = 1;
    wp::int32 var_356;
    wp::int32 var_357;
    const wp::int32 var_358 = 1;
    wp::int32 var_359;
    wp::int32 var_360;
    wp::int32 var_361;
    const wp::int32 var_362 = 0;
    bool var_363;
    const wp::int32 var_364 = 3;
    ReturnResult_9c597d10 var_365;
    wp::int32* var_366;
    const wp::int32 var_367 = 0;
    bool var_368;
    wp::int32 var_369;
    ReturnResult_9c597d10 var_370;
    const wp::int32 var_371 = 5;
    const wp::int32 var_372 = 1;
    wp::int32 var_373;
    const wp::int32 var_374 = 6;
    wp::range_t var_375;
    wp::int32 var_376;
    const wp::int32 var_377 = 1;
    wp::int32 var_378;
    const wp::int32 var_379 = 6;
    wp::range_t var_380;
    wp::int32 var_381;
    const wp::int32 var_382 = 1;
    wp::int32 var_383;
    const wp::int32 var_384 = 1;
    wp::int32 var_385;
    wp::int32 var_386;
    const wp::int32 var_387 = 1;
    wp::int32 var_388;
    wp::int32 var_389;
    wp::int32 var_390;
    const wp::int32 var_391 = 0;
    bool var_392;
    const wp::int32 var_393 = 3;
    ReturnResult_9c597d10 var_394;
    wp::int32* var_395;
    const wp::int32 var_396 = 0;
    bool var_397;
    wp::int32 var_398;
    ReturnResult_9c597d10 var_399;
    wp::vec_t<3, wp::float64> var_400;
    wp::float64 var_401;
    wp::float64 var_402;
    wp::float64 var_403;
    wp::vec_t<3, wp::float64> var_404;
    const wp::int32 var_405 = -1;
    //---------
    // forward
    // def mohr_coulomb_return(                                                               <L 192>
    // one = wp.float64(1.0)                                                                  <L 208>
    var_0 = 1.0;
    // scale = wp.max(wp.max(wp.abs(s_tr[0]), wp.abs(s_tr[2])), wp.max(wp.max(k_mc, t), one))       <L 209>
    var_2 = wp::extract(var_s_tr, var_1);
    var_3 = wp::abs(var_2);
    var_5 = wp::extract(var_s_tr, var_4);
    var_6 = wp::abs(var_5);
    var_7 = wp::max(var_3, var_6);
    var_8 = wp::max(var_k_mc, var_t);
    var_9 = wp::max(var_8, var_0);
    var_10 = wp::max(var_7, var_9);
    // res = ReturnResult()                                                                   <L 210>
    var_11 = ReturnResult_9c597d10();
    // res.stress = s_tr                                                                      <L 211>
    var_11.stress = var_s_tr;
    // res.dlam = wp.vec3d(wp.float64(0.0), wp.float64(0.0), wp.float64(0.0))                 <L 212>
    var_12 = 0.0;
    var_13 = 0.0;
    var_14 = 0.0;
    var_15 = wp::vec_t<3, wp::float64>(var_12, var_13, var_14);
    var_11.dlam = var_15;
    // res.active = ELASTIC                                                                   <L 213>
    var_11.active = var_16;
    // if yield_value(s_tr, sin_phi, k_mc, t) <= wp.float64(YIELD_TOL) * scale:               <L 214>
    var_17 = yield_value_0(var_s_tr, var_sin_phi, var_k_mc, var_t);
    var_18 = 1e-05;
    var_19 = wp::mul(var_18, var_10);
    var_20 = (var_17 <= var_19);
    if (var_20) {
        // return res                                                                         <L 215>
        return var_11;
    }
    // violated = violated_planes(s_tr, sin_phi, k_mc, t)                                     <L 216>
    var_21 = violated_planes_0(var_s_tr, var_sin_phi, var_k_mc, var_t);
    // for a in range(6):                                                                     <L 217>
    // if (violated >> a) & 1 == 1:                                                           <L 218>
    var_23 = wp::rshift(var_21, var_22);
    var_25 = wp::bit_and(var_23, var_24);
    var_27 = (var_25 == var_26);
    if (var_27) {
        // res = try_active_set(s_tr, a, a, a, 1, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)       <L 219>
        var_29 = try_active_set_0(var_s_tr, var_22, var_22, var_22, var_28, var_sin_phi, var_sin_psi, var_k_mc, var_t, var_lam_over_2g, var_10);
        // if res.active > 0:                                                                 <L 220>
        var_30 = &((var_29).active);
        var_33 = wp::load(var_30);
        var_32 = (var_33 > var_31);
        if (var_32) {
            // return res                                                                     <L 221>
            return var_29;
        }
    }
    var_34 = wp::where(var_27, var_29, var_11);
    // if (violated >> a) & 1 == 1:                                                           <L 218>
    var_36 = wp::rshift(var_21, var_35);
    var_38 = wp::bit_and(var_36, var_37);
    var_40 = (var_38 == var_39);
    if (var_40) {
        // res = try_active_set(s_tr, a, a, a, 1, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)       <L 219>
        var_42 = try_active_set_0(var_s_tr, var_35, var_35, var_35, var_41, var_sin_phi, var_sin_psi, var_k_mc, var_t, var_lam_over_2g, var_10);
        // if res.active > 0:                                                                 <L 220>
        var_43 = &((var_42).active);
        var_46 = wp::load(var_43);
        var_45 = (var_46 > var_44);
        if (var_45) {
            // return res                                                                     <L 221>
            return var_42;
        }
    }
    var_47 = wp::where(var_40, var_42, var_34);
    // if (violated >> a) & 1 == 1:                                                           <L 218>
    var_49 = wp::rshift(var_21, var_48);
    var_51 = wp::bit_and(var_49, var_50);
    var_53 = (var_51 == var_52);
    if (var_53) {
        // res = try_active_set(s_tr, a, a, a, 1, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)       <L 219>
        var_55 = try_active_set_0(var_s_tr, var_48, var_48, var_48, var_54, var_sin_phi, var_sin_psi, var_k_mc, var_t, var_lam_over_2g, var_10);
        // if res.active > 0:                                                                 <L 220>
        var_56 = &((var_55).active);
        var_59 = wp::load(var_56);
        var_58 = (var_59 > var_57);
        if (var_58) {
            // return res                                                                     <L 221>
            return var_55;
        }
    }
    var_60 = wp::where(var_53, var_55, var_47);
    // if (violated >> a) & 1 == 1:                                                           <L 218>
    var_62 = wp::rshift(var_21, var_61);
    var_64 = wp::bit_and(var_62, var_63);
    var_66 = (var_64 == var_65);
    if (var_66) {
        // res = try_active_set(s_tr, a, a, a, 1, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)       <L 219>
        var_68 = try_active_set_0(var_s_tr, var_61, var_61, var_61, var_67, var_sin_phi, var_sin_psi, var_k_mc, var_t, var_lam_over_2g, var_10);
        // if res.active > 0:                                                                 <L 220>
        var_69 = &((var_68).active);
        var_72 = wp::load(var_69);
        var_71 = (var_72 > var_70);
        if (var_71) {
            // return res                                                                     <L 221>
            return var_68;
        }
    }
    var_73 = wp::where(var_66, var_68, var_60);
    // if (violated >> a) & 1 == 1:                                                           <L 218>
    var_75 = wp::rshift(var_21, var_74);
    var_77 = wp::bit_and(var_75, var_76);
    var_79 = (var_77 == var_78);
    if (var_79) {
        // res = try_active_set(s_tr, a, a, a, 1, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)       <L 219>
        var_81 = try_active_set_0(var_s_tr, var_74, var_74, var_74, var_80, var_sin_phi, var_sin_psi, var_k_mc, var_t, var_lam_over_2g, var_10);
        // if res.active > 0:                                                                 <L 220>
        var_82 = &((var_81).active);
        var_85 = wp::load(var_82);
        var_84 = (var_85 > var_83);
        if (var_84) {
            // return res                                                                     <L 221>
            return var_81;
        }
    }
    var_86 = wp::where(var_79, var_81, var_73);
    // if (violated >> a) & 1 == 1:                                                           <L 218>
    var_88 = wp::rshift(var_21, var_87);
    var_90 = wp::bit_and(var_88, var_89);
    var_92 = (var_90 == var_91);
    if (var_92) {
        // res = try_active_set(s_tr, a, a, a, 1, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)       <L 219>
        var_94 = try_active_set_0(var_s_tr, var_87, var_87, var_87, var_93, var_sin_phi, var_sin_psi, var_k_mc, var_t, var_lam_over_2g, var_10);
        // if res.active > 0:                                                                 <L 220>
        var_95 = &((var_94).active);
        var_98 = wp::load(var_95);
        var_97 = (var_98 > var_96);
        if (var_97) {
            // return res                                                                     <L 221>
            return var_94;
        }
    }
    var_99 = wp::where(var_92, var_94, var_86);
    // for a in range(6):                                                                     <L 222>
    // for b in range(a + 1, 6):                                                              <L 223>
    var_102 = wp::add(var_100, var_101);
    var_104 = wp::range(var_102, var_103);
    start_for_7:;
        if (iter_cmp(var_104) == 0) goto end_for_7;
        var_105 = wp::iter_next(var_104);
        // if (violated & ((1 << a) | (1 << b))) != 0:                                        <L 224>
        var_107 = wp::lshift(var_106, var_100);
        var_109 = wp::lshift(var_108, var_105);
        var_110 = wp::bit_or(var_107, var_109);
        var_111 = wp::bit_and(var_21, var_110);
        var_113 = (var_111 != var_112);
        if (var_113) {
            // res = try_active_set(s_tr, a, b, b, 2, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)       <L 225>
            var_115 = try_active_set_0(var_s_tr, var_100, var_105, var_105, var_114, var_sin_phi, var_sin_psi, var_k_mc, var_t, var_lam_over_2g, var_10);
            // if res.active > 0:                                                             <L 226>
            var_116 = &((var_115).active);
            var_119 = wp::load(var_116);
            var_118 = (var_119 > var_117);
            if (var_118) {
                // return res                                                                 <L 227>
                return var_115;
            }
        }
        var_120 = wp::where(var_113, var_115, var_99);
        wp::assign(var_99, var_120);
        goto start_for_7;
    end_for_7:;
    // for b in range(a + 1, 6):                                                              <L 223>
    var_123 = wp::add(var_121, var_122);
    var_125 = wp::range(var_123, var_124);
    start_for_10:;
        if (iter_cmp(var_125) == 0) goto end_for_10;
        var_126 = wp::iter_next(var_125);
        // if (violated & ((1 << a) | (1 << b))) != 0:                                        <L 224>
        var_128 = wp::lshift(var_127, var_121);
        var_130 = wp::lshift(var_129, var_126);
        var_131 = wp::bit_or(var_128, var_130);
        var_132 = wp::bit_and(var_21, var_131);
        var_134 = (var_132 != var_133);
        if (var_134) {
            // res = try_active_set(s_tr, a, b, b, 2, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)       <L 225>
            var_136 = try_active_set_0(var_s_tr, var_121, var_126, var_126, var_135, var_sin_phi, var_sin_psi, var_k_mc, var_t, var_lam_over_2g, var_10);
            // if res.active > 0:                                                             <L 226>
            var_137 = &((var_136).active);
            var_140 = wp::load(var_137);
            var_139 = (var_140 > var_138);
            if (var_139) {
                // return res                                                                 <L 227>
                return var_136;
            }
        }
        var_141 = wp::where(var_134, var_136, var_99);
        wp::assign(var_99, var_141);
        goto start_for_10;
    end_for_10:;
    // for b in range(a + 1, 6):                                                              <L 223>
    var_144 = wp::add(var_142, var_143);
    var_146 = wp::range(var_144, var_145);
    start_for_13:;
        if (iter_cmp(var_146) == 0) goto end_for_13;
        var_147 = wp::iter_next(var_146);
        // if (violated & ((1 << a) | (1 << b))) != 0:                                        <L 224>
        var_149 = wp::lshift(var_148, var_142);
        var_151 = wp::lshift(var_150, var_147);
        var_152 = wp::bit_or(var_149, var_151);
        var_153 = wp::bit_and(var_21, var_152);
        var_155 = (var_153 != var_154);
        if (var_155) {
            // res = try_active_set(s_tr, a, b, b, 2, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)       <L 225>
            var_157 = try_active_set_0(var_s_tr, var_142, var_147, var_147, var_156, var_sin_phi, var_sin_psi, var_k_mc, var_t, var_lam_over_2g, var_10);
            // if res.active > 0:                                                             <L 226>
            var_158 = &((var_157).active);
            var_161 = wp::load(var_158);
            var_160 = (var_161 > var_159);
            if (var_160) {
                // return res                                                                 <L 227>
                return var_157;
            }
        }
        var_162 = wp::where(var_155, var_157, var_99);
        wp::assign(var_99, var_162);
        goto start_for_13;
    end_for_13:;
    // for b in range(a + 1, 6):                                                              <L 223>
    var_165 = wp::add(var_163, var_164);
    var_167 = wp::range(var_165, var_166);
    start_for_16:;
        if (iter_cmp(var_167) == 0) goto end_for_16;
        var_168 = wp::iter_next(var_167);
        // if (violated & ((1 << a) | (1 << b))) != 0:                                        <L 224>
        var_170 = wp::lshift(var_169, var_163);
        var_172 = wp::lshift(var_171, var_168);
        var_173 = wp::bit_or(var_170, var_172);
        var_174 = wp::bit_and(var_21, var_173);
        var_176 = (var_174 != var_175);
        if (var_176) {
            // res = try_active_set(s_tr, a, b, b, 2, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)       <L 225>
            var_178 = try_active_set_0(var_s_tr, var_163, var_168, var_168, var_177, var_sin_phi, var_sin_psi, var_k_mc, var_t, var_lam_over_2g, var_10);
            // if res.active > 0:                                                             <L 226>
            var_179 = &((var_178).active);
            var_182 = wp::load(var_179);
            var_181 = (var_182 > var_180);
            if (var_181) {
                // return res                                                                 <L 227>
                return var_178;
            }
        }
        var_183 = wp::where(var_176, var_178, var_99);
        wp::assign(var_99, var_183);
        goto start_for_16;
    end_for_16:;
    // for b in range(a + 1, 6):                                                              <L 223>
    var_186 = wp::add(var_184, var_185);
    var_188 = wp::range(var_186, var_187);
    start_for_19:;
        if (iter_cmp(var_188) == 0) goto end_for_19;
        var_189 = wp::iter_next(var_188);
        // if (violated & ((1 << a) | (1 << b))) != 0:                                        <L 224>
        var_191 = wp::lshift(var_190, var_184);
        var_193 = wp::lshift(var_192, var_189);
        var_194 = wp::bit_or(var_191, var_193);
        var_195 = wp::bit_and(var_21, var_194);
        var_197 = (var_195 != var_196);
        if (var_197) {
            // res = try_active_set(s_tr, a, b, b, 2, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)       <L 225>
            var_199 = try_active_set_0(var_s_tr, var_184, var_189, var_189, var_198, var_sin_phi, var_sin_psi, var_k_mc, var_t, var_lam_over_2g, var_10);
            // if res.active > 0:                                                             <L 226>
            var_200 = &((var_199).active);
            var_203 = wp::load(var_200);
            var_202 = (var_203 > var_201);
            if (var_202) {
                // return res                                                                 <L 227>
                return var_199;
            }
        }
        var_204 = wp::where(var_197, var_199, var_99);
        wp::assign(var_99, var_204);
        goto start_for_19;
    end_for_19:;
    // for b in range(a + 1, 6):                                                              <L 223>
    var_207 = wp::add(var_205, var_206);
    var_209 = wp::range(var_207, var_208);
    start_for_22:;
        if (iter_cmp(var_209) == 0) goto end_for_22;
        var_210 = wp::iter_next(var_209);
        // if (violated & ((1 << a) | (1 << b))) != 0:                                        <L 224>
        var_212 = wp::lshift(var_211, var_205);
        var_214 = wp::lshift(var_213, var_210);
        var_215 = wp::bit_or(var_212, var_214);
        var_216 = wp::bit_and(var_21, var_215);
        var_218 = (var_216 != var_217);
        if (var_218) {
            // res = try_active_set(s_tr, a, b, b, 2, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)       <L 225>
            var_220 = try_active_set_0(var_s_tr, var_205, var_210, var_210, var_219, var_sin_phi, var_sin_psi, var_k_mc, var_t, var_lam_over_2g, var_10);
            // if res.active > 0:                                                             <L 226>
            var_221 = &((var_220).active);
            var_224 = wp::load(var_221);
            var_223 = (var_224 > var_222);
            if (var_223) {
                // return res                                                                 <L 227>
                return var_220;
            }
        }
        var_225 = wp::where(var_218, var_220, var_99);
        wp::assign(var_99, var_225);
        goto start_for_22;
    end_for_22:;
    // for a in range(6):                                                                     <L 228>
    // for b in range(a + 1, 6):                                                              <L 229>
    var_228 = wp::add(var_226, var_227);
    var_230 = wp::range(var_228, var_229);
    start_for_25:;
        if (iter_cmp(var_230) == 0) goto end_for_25;
        var_231 = wp::iter_next(var_230);
        // for c in range(b + 1, 6):                                                          <L 230>
        var_233 = wp::add(var_231, var_232);
        var_235 = wp::range(var_233, var_234);
        start_for_27:;
            if (iter_cmp(var_235) == 0) goto end_for_27;
            var_236 = wp::iter_next(var_235);
            // if (violated & ((1 << a) | (1 << b) | (1 << c))) != 0:                         <L 231>
            var_238 = wp::lshift(var_237, var_226);
            var_240 = wp::lshift(var_239, var_231);
            var_241 = wp::bit_or(var_238, var_240);
            var_243 = wp::lshift(var_242, var_236);
            var_244 = wp::bit_or(var_241, var_243);
            var_245 = wp::bit_and(var_21, var_244);
            var_247 = (var_245 != var_246);
            if (var_247) {
                // res = try_active_set(s_tr, a, b, c, 3, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)       <L 232>
                var_249 = try_active_set_0(var_s_tr, var_226, var_231, var_236, var_248, var_sin_phi, var_sin_psi, var_k_mc, var_t, var_lam_over_2g, var_10);
                // if res.active > 0:                                                         <L 233>
                var_250 = &((var_249).active);
                var_253 = wp::load(var_250);
                var_252 = (var_253 > var_251);
                if (var_252) {
                    // return res                                                             <L 234>
                    return var_249;
                }
            }
            var_254 = wp::where(var_247, var_249, var_99);
            wp::assign(var_99, var_254);
            goto start_for_27;
        end_for_27:;
        goto start_for_25;
    end_for_25:;
    // for b in range(a + 1, 6):                                                              <L 229>
    var_257 = wp::add(var_255, var_256);
    var_259 = wp::range(var_257, var_258);
    start_for_30:;
        if (iter_cmp(var_259) == 0) goto end_for_30;
        var_260 = wp::iter_next(var_259);
        // for c in range(b + 1, 6):                                                          <L 230>
        var_262 = wp::add(var_260, var_261);
        var_264 = wp::range(var_262, var_263);
        start_for_32:;
            if (iter_cmp(var_264) == 0) goto end_for_32;
            var_265 = wp::iter_next(var_264);
            // if (violated & ((1 << a) | (1 << b) | (1 << c))) != 0:                         <L 231>
            var_267 = wp::lshift(var_266, var_255);
            var_269 = wp::lshift(var_268, var_260);
            var_270 = wp::bit_or(var_267, var_269);
            var_272 = wp::lshift(var_271, var_265);
            var_273 = wp::bit_or(var_270, var_272);
            var_274 = wp::bit_and(var_21, var_273);
            var_276 = (var_274 != var_275);
            if (var_276) {
                // res = try_active_set(s_tr, a, b, c, 3, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)       <L 232>
                var_278 = try_active_set_0(var_s_tr, var_255, var_260, var_265, var_277, var_sin_phi, var_sin_psi, var_k_mc, var_t, var_lam_over_2g, var_10);
                // if res.active > 0:                                                         <L 233>
                var_279 = &((var_278).active);
                var_282 = wp::load(var_279);
                var_281 = (var_282 > var_280);
                if (var_281) {
                    // return res                                                             <L 234>
                    return var_278;
                }
            }
            var_283 = wp::where(var_276, var_278, var_99);
            wp::assign(var_99, var_283);
            goto start_for_32;
        end_for_32:;
        wp::assign(var_236, var_265);
        goto start_for_30;
    end_for_30:;
    // for b in range(a + 1, 6):                                                              <L 229>
    var_286 = wp::add(var_284, var_285);
    var_288 = wp::range(var_286, var_287);
    start_for_35:;
        if (iter_cmp(var_288) == 0) goto end_for_35;
        var_289 = wp::iter_next(var_288);
        // for c in range(b + 1, 6):                                                          <L 230>
        var_291 = wp::add(var_289, var_290);
        var_293 = wp::range(var_291, var_292);
        start_for_37:;
            if (iter_cmp(var_293) == 0) goto end_for_37;
            var_294 = wp::iter_next(var_293);
            // if (violated & ((1 << a) | (1 << b) | (1 << c))) != 0:                         <L 231>
            var_296 = wp::lshift(var_295, var_284);
            var_298 = wp::lshift(var_297, var_289);
            var_299 = wp::bit_or(var_296, var_298);
            var_301 = wp::lshift(var_300, var_294);
            var_302 = wp::bit_or(var_299, var_301);
            var_303 = wp::bit_and(var_21, var_302);
            var_305 = (var_303 != var_304);
            if (var_305) {
                // res = try_active_set(s_tr, a, b, c, 3, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)       <L 232>
                var_307 = try_active_set_0(var_s_tr, var_284, var_289, var_294, var_306, var_sin_phi, var_sin_psi, var_k_mc, var_t, var_lam_over_2g, var_10);
                // if res.active > 0:                                                         <L 233>
                var_308 = &((var_307).active);
                var_311 = wp::load(var_308);
                var_310 = (var_311 > var_309);
                if (var_310) {
                    // return res                                                             <L 234>
                    return var_307;
                }
            }
            var_312 = wp::where(var_305, var_307, var_99);
            wp::assign(var_99, var_312);
            goto start_for_37;
        end_for_37:;
        wp::assign(var_236, var_294);
        goto start_for_35;
    end_for_35:;
    // for b in range(a + 1, 6):                                                              <L 229>
    var_315 = wp::add(var_313, var_314);
    var_317 = wp::range(var_315, var_316);
    start_for_40:;
        if (iter_cmp(var_317) == 0) goto end_for_40;
        var_318 = wp::iter_next(var_317);
        // for c in range(b + 1, 6):                                                          <L 230>
        var_320 = wp::add(var_318, var_319);
        var_322 = wp::range(var_320, var_321);
        start_for_42:;
            if (iter_cmp(var_322) == 0) goto end_for_42;
            var_323 = wp::iter_next(var_322);
            // if (violated & ((1 << a) | (1 << b) | (1 << c))) != 0:                         <L 231>
            var_325 = wp::lshift(var_324, var_313);
            var_327 = wp::lshift(var_326, var_318);
            var_328 = wp::bit_or(var_325, var_327);
            var_330 = wp::lshift(var_329, var_323);
            var_331 = wp::bit_or(var_328, var_330);
            var_332 = wp::bit_and(var_21, var_331);
            var_334 = (var_332 != var_333);
            if (var_334) {
                // res = try_active_set(s_tr, a, b, c, 3, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)       <L 232>
                var_336 = try_active_set_0(var_s_tr, var_313, var_318, var_323, var_335, var_sin_phi, var_sin_psi, var_k_mc, var_t, var_lam_over_2g, var_10);
                // if res.active > 0:                                                         <L 233>
                var_337 = &((var_336).active);
                var_340 = wp::load(var_337);
                var_339 = (var_340 > var_338);
                if (var_339) {
                    // return res                                                             <L 234>
                    return var_336;
                }
            }
            var_341 = wp::where(var_334, var_336, var_99);
            wp::assign(var_99, var_341);
            goto start_for_42;
        end_for_42:;
        wp::assign(var_236, var_323);
        goto start_for_40;
    end_for_40:;
    // for b in range(a + 1, 6):                                                              <L 229>
    var_344 = wp::add(var_342, var_343);
    var_346 = wp::range(var_344, var_345);
    start_for_45:;
        if (iter_cmp(var_346) == 0) goto end_for_45;
        var_347 = wp::iter_next(var_346);
        // for c in range(b + 1, 6):                                                          <L 230>
        var_349 = wp::add(var_347, var_348);
        var_351 = wp::range(var_349, var_350);
        start_for_47:;
            if (iter_cmp(var_351) == 0) goto end_for_47;
            var_352 = wp::iter_next(var_351);
            // if (violated & ((1 << a) | (1 << b) | (1 << c))) != 0:                         <L 231>
            var_354 = wp::lshift(var_353, var_342);
            var_356 = wp::lshift(var_355, var_347);
            var_357 = wp::bit_or(var_354, var_356);
            var_359 = wp::lshift(var_358, var_352);
            var_360 = wp::bit_or(var_357, var_359);
            var_361 = wp::bit_and(var_21, var_360);
            var_363 = (var_361 != var_362);
            if (var_363) {
                // res = try_active_set(s_tr, a, b, c, 3, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)       <L 232>
                var_365 = try_active_set_0(var_s_tr, var_342, var_347, var_352, var_364, var_sin_phi, var_sin_psi, var_k_mc, var_t, var_lam_over_2g, var_10);
                // if res.active > 0:                                                         <L 233>
                var_366 = &((var_365).active);
                var_369 = wp::load(var_366);
                var_368 = (var_369 > var_367);
                if (var_368) {
                    // return res                                                             <L 234>
                    return var_365;
                }
            }
            var_370 = wp::where(var_363, var_365, var_99);
            wp::assign(var_99, var_370);
            goto start_for_47;
        end_for_47:;
        wp::assign(var_236, var_352);
        goto start_for_45;
    end_for_45:;
    // for b in range(a + 1, 6):                                                              <L 229>
    var_373 = wp::add(var_371, var_372);
    var_375 = wp::range(var_373, var_374);
    start_for_50:;
        if (iter_cmp(var_375) == 0) goto end_for_50;
        var_376 = wp::iter_next(var_375);
        // for c in range(b + 1, 6):                                                          <L 230>
        var_378 = wp::add(var_376, var_377);
        var_380 = wp::range(var_378, var_379);
        start_for_52:;
            if (iter_cmp(var_380) == 0) goto end_for_52;
            var_381 = wp::iter_next(var_380);
            // if (violated & ((1 << a) | (1 << b) | (1 << c))) != 0:                         <L 231>
            var_383 = wp::lshift(var_382, var_371);
            var_385 = wp::lshift(var_384, var_376);
            var_386 = wp::bit_or(var_383, var_385);
            var_388 = wp::lshift(var_387, var_381);
            var_389 = wp::bit_or(var_386, var_388);
            var_390 = wp::bit_and(var_21, var_389);
            var_392 = (var_390 != var_391);
            if (var_392) {
                // res = try_active_set(s_tr, a, b, c, 3, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)       <L 232>
                var_394 = try_active_set_0(var_s_tr, var_371, var_376, var_381, var_393, var_sin_phi, var_sin_psi, var_k_mc, var_t, var_lam_over_2g, var_10);
                // if res.active > 0:                                                         <L 233>
                var_395 = &((var_394).active);
                var_398 = wp::load(var_395);
                var_397 = (var_398 > var_396);
                if (var_397) {
                    // return res                                                             <L 234>
                    return var_394;
                }
            }
            var_399 = wp::where(var_392, var_394, var_99);
            wp::assign(var_99, var_399);
            goto start_for_52;
        end_for_52:;
        wp::assign(var_236, var_381);
        goto start_for_50;
    end_for_50:;
    // res.stress = wp.vec3d(t, t, t)                                                         <L 237>
    var_400 = wp::vec_t<3, wp::float64>(var_t, var_t, var_t);
    var_99.stress = var_400;
    // res.dlam = wp.vec3d(wp.float64(0.0), wp.float64(0.0), wp.float64(0.0))                 <L 238>
    var_401 = 0.0;
    var_402 = 0.0;
    var_403 = 0.0;
    var_404 = wp::vec_t<3, wp::float64>(var_401, var_402, var_403);
    var_99.dlam = var_404;
    // res.active = FALLBACK                                                                  <L 239>
    var_99.active = var_405;
    // return res                                                                             <L 240>
    return var_99;
}


// /work/main/src/matgns/mpm/return_mapping.py:243
static wp::vec_t<4, wp::float32> plane_strain_return_0(
    wp::vec_t<4, wp::float32> var_sig,
    wp::float32 var_sin_phi,
    wp::float32 var_sin_psi,
    wp::float32 var_k_mc,
    wp::float32 var_t,
    wp::float32 var_lam_over_2g)
{
    //---------
    // primal vars
    const wp::float32 var_0 = 0.5;
    const wp::int32 var_1 = 0;
    wp::float32 var_2;
    const wp::int32 var_3 = 1;
    wp::float32 var_4;
    wp::float32 var_5;
    wp::float32 var_6;
    const wp::float32 var_7 = 0.5;
    const wp::int32 var_8 = 0;
    wp::float32 var_9;
    const wp::int32 var_10 = 1;
    wp::float32 var_11;
    wp::float32 var_12;
    wp::float32 var_13;
    wp::float32 var_14;
    const wp::int32 var_15 = 2;
    wp::float32 var_16;
    const wp::int32 var_17 = 2;
    wp::float32 var_18;
    wp::float32 var_19;
    wp::float32 var_20;
    wp::float32 var_21;
    const wp::float32 var_22 = 1.0;
    const wp::float32 var_23 = 0.0;
    const wp::float32 var_24 = 0.0;
    bool var_25;
    wp::float32 var_26;
    const wp::int32 var_27 = 2;
    wp::float32 var_28;
    wp::float32 var_29;
    wp::float32 var_30;
    wp::float32 var_31;
    wp::float32 var_32;
    wp::float32 var_33;
    const wp::int32 var_34 = 3;
    wp::float32 var_35;
    wp::float64 var_36;
    wp::float64 var_37;
    wp::float64 var_38;
    wp::vec_t<3, wp::float64> var_39;
    const wp::int32 var_40 = 2;
    bool var_41;
    wp::vec_t<3, wp::float64> var_42;
    const wp::int32 var_43 = 0;
    bool var_44;
    wp::vec_t<3, wp::float64> var_45;
    const wp::int32 var_46 = 1;
    wp::vec_t<3, wp::float64> var_47;
    wp::int32 var_48;
    wp::vec_t<3, wp::float64> var_49;
    wp::int32 var_50;
    wp::float64 var_51;
    wp::float64 var_52;
    wp::float64 var_53;
    wp::float64 var_54;
    wp::float64 var_55;
    ReturnResult_9c597d10 var_56;
    wp::int32* var_57;
    const wp::int32 var_58 = 0;
    bool var_59;
    wp::int32 var_60;
    wp::vec_t<3, wp::float64>* var_61;
    wp::vec_t<3, wp::float64> var_62;
    wp::vec_t<3, wp::float64> var_63;
    const wp::int32 var_64 = 0;
    wp::float64 var_65;
    wp::float32 var_66;
    const wp::int32 var_67 = 1;
    wp::float64 var_68;
    wp::float32 var_69;
    const wp::int32 var_70 = 2;
    wp::float64 var_71;
    wp::float32 var_72;
    const wp::int32 var_73 = 0;
    bool var_74;
    const wp::int32 var_75 = 0;
    wp::float64 var_76;
    wp::float32 var_77;
    const wp::int32 var_78 = 1;
    wp::float64 var_79;
    wp::float32 var_80;
    const wp::int32 var_81 = 2;
    wp::float64 var_82;
    wp::float32 var_83;
    const wp::int32 var_84 = 1;
    bool var_85;
    const wp::int32 var_86 = 0;
    wp::float64 var_87;
    wp::float32 var_88;
    const wp::int32 var_89 = 1;
    wp::float64 var_90;
    wp::float32 var_91;
    const wp::int32 var_92 = 2;
    wp::float64 var_93;
    wp::float32 var_94;
    wp::float32 var_95;
    wp::float32 var_96;
    wp::float32 var_97;
    wp::float32 var_98;
    wp::float32 var_99;
    wp::float32 var_100;
    const wp::float32 var_101 = 0.5;
    wp::float32 var_102;
    wp::float32 var_103;
    const wp::float32 var_104 = 0.5;
    wp::float32 var_105;
    wp::float32 var_106;
    wp::float32 var_107;
    wp::float32 var_108;
    wp::float32 var_109;
    wp::float32 var_110;
    wp::float32 var_111;
    wp::vec_t<4, wp::float32> var_112;
    //---------
    // forward
    // def plane_strain_return(                                                               <L 244>
    // mean = 0.5 * (sig[0] + sig[1])                                                         <L 248>
    var_2 = wp::extract(var_sig, var_1);
    var_4 = wp::extract(var_sig, var_3);
    var_5 = wp::add(var_2, var_4);
    var_6 = wp::mul(var_0, var_5);
    // half = 0.5 * (sig[0] - sig[1])                                                         <L 249>
    var_9 = wp::extract(var_sig, var_8);
    var_11 = wp::extract(var_sig, var_10);
    var_12 = wp::sub(var_9, var_11);
    var_13 = wp::mul(var_7, var_12);
    // radius = wp.sqrt(half * half + sig[2] * sig[2])                                        <L 250>
    var_14 = wp::mul(var_13, var_13);
    var_16 = wp::extract(var_sig, var_15);
    var_18 = wp::extract(var_sig, var_17);
    var_19 = wp::mul(var_16, var_18);
    var_20 = wp::add(var_14, var_19);
    var_21 = wp::sqrt(var_20);
    // c2 = 1.0                                                                               <L 251>
    // s2 = 0.0                                                                               <L 252>
    // if radius > 0.0:                                                                       <L 253>
    var_25 = (var_21 > var_24);
    if (var_25) {
        // c2 = half / radius                                                                 <L 254>
        var_26 = wp::div(var_13, var_21);
        // s2 = sig[2] / radius                                                               <L 255>
        var_28 = wp::extract(var_sig, var_27);
        var_29 = wp::div(var_28, var_21);
    }
    var_30 = wp::where(var_25, var_26, var_22);
    var_31 = wp::where(var_25, var_29, var_23);
    // s_a = mean + radius                                                                    <L 256>
    var_32 = wp::add(var_6, var_21);
    // s_b = mean - radius                                                                    <L 257>
    var_33 = wp::sub(var_6, var_21);
    // s_z = sig[3]                                                                           <L 258>
    var_35 = wp::extract(var_sig, var_34);
    // da = wp.float64(s_a)                                                                   <L 260>
    var_36 = wp::float64(var_32);
    // db = wp.float64(s_b)                                                                   <L 261>
    var_37 = wp::float64(var_33);
    // dz = wp.float64(s_z)                                                                   <L 262>
    var_38 = wp::float64(var_35);
    // trial = wp.vec3d(da, db, dz)                                                           <L 263>
    var_39 = wp::vec_t<3, wp::float64>(var_36, var_37, var_38);
    // zpos = 2                                                                               <L 264>
    // if s_z >= s_a:                                                                         <L 265>
    var_41 = (var_35 >= var_32);
    if (var_41) {
        // trial = wp.vec3d(dz, da, db)                                                       <L 266>
        var_42 = wp::vec_t<3, wp::float64>(var_38, var_36, var_37);
        // zpos = 0                                                                           <L 267>
    }
    if (!var_41) {
        // elif s_z >= s_b:                                                                   <L 268>
        var_44 = (var_35 >= var_33);
        if (var_44) {
            // trial = wp.vec3d(da, dz, db)                                                   <L 269>
            var_45 = wp::vec_t<3, wp::float64>(var_36, var_38, var_37);
            // zpos = 1                                                                       <L 270>
        }
        var_47 = wp::where(var_44, var_45, var_39);
        var_48 = wp::where(var_44, var_46, var_40);
    }
    var_49 = wp::where(var_41, var_42, var_47);
    var_50 = wp::where(var_41, var_43, var_48);
    // res = mohr_coulomb_return(                                                             <L 271>
    // trial, wp.float64(sin_phi), wp.float64(sin_psi), wp.float64(k_mc), wp.float64(t), wp.float64(lam_over_2g)       <L 272>
    var_51 = wp::float64(var_sin_phi);
    var_52 = wp::float64(var_sin_psi);
    var_53 = wp::float64(var_k_mc);
    var_54 = wp::float64(var_t);
    var_55 = wp::float64(var_lam_over_2g);
    var_56 = mohr_coulomb_return_0(var_49, var_51, var_52, var_53, var_54, var_55);
    // if res.active == ELASTIC:                                                              <L 274>
    var_57 = &((var_56).active);
    var_60 = wp::load(var_57);
    var_59 = (var_60 == var_58);
    if (var_59) {
        // return sig                                                                         <L 275>
        return var_sig;
    }
    // out = res.stress                                                                       <L 276>
    var_61 = &((var_56).stress);
    var_63 = wp::load(var_61);
    var_62 = wp::copy(var_63);
    // new_a = float(out[0])                                                                  <L 277>
    var_65 = wp::extract(var_62, var_64);
    var_66 = wp::float(var_65);
    // new_b = float(out[1])                                                                  <L 278>
    var_68 = wp::extract(var_62, var_67);
    var_69 = wp::float(var_68);
    // new_z = float(out[2])                                                                  <L 279>
    var_71 = wp::extract(var_62, var_70);
    var_72 = wp::float(var_71);
    // if zpos == 0:                                                                          <L 280>
    var_74 = (var_50 == var_73);
    if (var_74) {
        // new_z = float(out[0])                                                              <L 281>
        var_76 = wp::extract(var_62, var_75);
        var_77 = wp::float(var_76);
        // new_a = float(out[1])                                                              <L 282>
        var_79 = wp::extract(var_62, var_78);
        var_80 = wp::float(var_79);
        // new_b = float(out[2])                                                              <L 283>
        var_82 = wp::extract(var_62, var_81);
        var_83 = wp::float(var_82);
    }
    if (!var_74) {
        // elif zpos == 1:                                                                    <L 284>
        var_85 = (var_50 == var_84);
        if (var_85) {
            // new_a = float(out[0])                                                          <L 285>
            var_87 = wp::extract(var_62, var_86);
            var_88 = wp::float(var_87);
            // new_z = float(out[1])                                                          <L 286>
            var_90 = wp::extract(var_62, var_89);
            var_91 = wp::float(var_90);
            // new_b = float(out[2])                                                          <L 287>
            var_93 = wp::extract(var_62, var_92);
            var_94 = wp::float(var_93);
        }
        var_95 = wp::where(var_85, var_88, var_66);
        var_96 = wp::where(var_85, var_94, var_69);
        var_97 = wp::where(var_85, var_91, var_72);
    }
    var_98 = wp::where(var_74, var_80, var_95);
    var_99 = wp::where(var_74, var_83, var_96);
    var_100 = wp::where(var_74, var_77, var_97);
    // new_mean = 0.5 * (new_a + new_b)                                                       <L 288>
    var_102 = wp::add(var_98, var_99);
    var_103 = wp::mul(var_101, var_102);
    // new_half = 0.5 * (new_a - new_b)                                                       <L 289>
    var_105 = wp::sub(var_98, var_99);
    var_106 = wp::mul(var_104, var_105);
    // return wp.vec4(new_mean + new_half * c2, new_mean - new_half * c2, new_half * s2, new_z)       <L 290>
    var_107 = wp::mul(var_106, var_30);
    var_108 = wp::add(var_103, var_107);
    var_109 = wp::mul(var_106, var_30);
    var_110 = wp::sub(var_103, var_109);
    var_111 = wp::mul(var_106, var_31);
    var_112 = wp::vec_t<4, wp::float32>(var_108, var_110, var_111, var_100);
    return var_112;
}


// /work/main/src/matgns/mpm/kernels.py:248
static wp::vec_t<4, wp::float32> particle_kernels__locals__constitutive_update_0(
    wp::int32 var_p,
    wp::mat_t<2, 2, wp::float32> var_vel_grad,
    wp::float32 var_dt,
    SceneParams_cc0d9e86 var_sp,
    wp::array_t<wp::vec_t<4, wp::float32>> var_stress,
    wp::array_t<wp::float32> var_volume)
{
    //---------
    // primal vars
    const wp::float32 var_0 = 0.5;
    wp::mat_t<2, 2, wp::float32> var_1;
    wp::mat_t<2, 2, wp::float32> var_2;
    wp::mat_t<2, 2, wp::float32> var_3;
    wp::mat_t<2, 2, wp::float32> var_4;
    const wp::float32 var_5 = 0.5;
    wp::mat_t<2, 2, wp::float32> var_6;
    wp::mat_t<2, 2, wp::float32> var_7;
    wp::mat_t<2, 2, wp::float32> var_8;
    wp::mat_t<2, 2, wp::float32> var_9;
    wp::vec_t<4, wp::float32>* var_10;
    wp::vec_t<4, wp::float32> var_11;
    wp::vec_t<4, wp::float32> var_12;
    const wp::int32 var_13 = 0;
    wp::float32 var_14;
    const wp::int32 var_15 = 2;
    wp::float32 var_16;
    const wp::int32 var_17 = 2;
    wp::float32 var_18;
    const wp::int32 var_19 = 1;
    wp::float32 var_20;
    wp::mat_t<2, 2, wp::float32> var_21;
    wp::mat_t<2, 2, wp::float32> var_22;
    wp::mat_t<2, 2, wp::float32> var_23;
    wp::mat_t<2, 2, wp::float32> var_24;
    wp::mat_t<2, 2, wp::float32> var_25;
    const wp::int32 var_26 = 0;
    const wp::int32 var_27 = 0;
    wp::float32 var_28;
    const wp::int32 var_29 = 1;
    const wp::int32 var_30 = 1;
    wp::float32 var_31;
    wp::float32 var_32;
    wp::float32* var_33;
    wp::float32 var_34;
    wp::float32 var_35;
    const wp::int32 var_36 = 2;
    wp::mat_t<2, 2, wp::float32> var_37;
    wp::mat_t<2, 2, wp::float32> var_38;
    wp::mat_t<2, 2, wp::float32> var_39;
    const wp::float32 var_40 = 2.0;
    wp::float32* var_41;
    wp::float32 var_42;
    wp::float32 var_43;
    wp::mat_t<2, 2, wp::float32> var_44;
    wp::mat_t<2, 2, wp::float32> var_45;
    const wp::int32 var_46 = 0;
    const wp::int32 var_47 = 0;
    wp::float32 var_48;
    const wp::int32 var_49 = 1;
    const wp::int32 var_50 = 1;
    wp::float32 var_51;
    const wp::float32 var_52 = 0.5;
    const wp::int32 var_53 = 0;
    const wp::int32 var_54 = 1;
    wp::float32 var_55;
    const wp::int32 var_56 = 1;
    const wp::int32 var_57 = 0;
    wp::float32 var_58;
    wp::float32 var_59;
    wp::float32 var_60;
    const wp::int32 var_61 = 3;
    wp::float32 var_62;
    wp::float32* var_63;
    wp::float32 var_64;
    wp::float32 var_65;
    wp::float32 var_66;
    wp::vec_t<4, wp::float32> var_67;
    wp::float32* var_68;
    wp::float32* var_69;
    wp::float32* var_70;
    wp::float32* var_71;
    wp::float32* var_72;
    const wp::float32 var_73 = 2.0;
    wp::float32* var_74;
    wp::float32 var_75;
    wp::float32 var_76;
    wp::float32 var_77;
    wp::float32 var_78;
    wp::vec_t<4, wp::float32> var_79;
    wp::float32 var_80;
    wp::float32 var_81;
    wp::float32 var_82;
    wp::float32 var_83;
    wp::float32* var_84;
    const wp::int32 var_85 = 2;
    wp::mat_t<2, 2, wp::float32> var_86;
    wp::mat_t<2, 2, wp::float32> var_87;
    wp::mat_t<2, 2, wp::float32> var_88;
    wp::float32 var_89;
    wp::float32 var_90;
    wp::float32 var_91;
    //---------
    // forward
    // def constitutive_update(                                                               <L 249>
    // de = 0.5 * (vel_grad + wp.transpose(vel_grad)) * dt  # plane strain: d eps_zz = 0       <L 258>
    var_1 = wp::transpose(var_vel_grad);
    var_2 = wp::add(var_vel_grad, var_1);
    var_3 = wp::mul(var_0, var_2);
    var_4 = wp::mul(var_3, var_dt);
    // spin = 0.5 * (vel_grad - wp.transpose(vel_grad)) * dt                                  <L 259>
    var_6 = wp::transpose(var_vel_grad);
    var_7 = wp::sub(var_vel_grad, var_6);
    var_8 = wp::mul(var_5, var_7);
    var_9 = wp::mul(var_8, var_dt);
    // sig = stress[p]                                                                        <L 260>
    var_10 = wp::address(var_stress, var_p);
    var_12 = wp::load(var_10);
    var_11 = wp::copy(var_12);
    // sig2 = wp.mat22(sig[0], sig[2], sig[2], sig[1])                                        <L 261>
    var_14 = wp::extract(var_11, var_13);
    var_16 = wp::extract(var_11, var_15);
    var_18 = wp::extract(var_11, var_17);
    var_20 = wp::extract(var_11, var_19);
    var_21 = wp::mat_t<2, 2, wp::float32>(var_14, var_16, var_18, var_20);
    // sig2 = sig2 + spin * sig2 - sig2 * spin                                                <L 262>
    var_22 = wp::mul(var_9, var_21);
    var_23 = wp::add(var_21, var_22);
    var_24 = wp::mul(var_21, var_9);
    var_25 = wp::sub(var_23, var_24);
    // tr = de[0, 0] + de[1, 1]                                                               <L 263>
    var_28 = wp::extract(var_4, var_26, var_27);
    var_31 = wp::extract(var_4, var_29, var_30);
    var_32 = wp::add(var_28, var_31);
    // sig2 = sig2 + sp.lam * tr * wp.identity(n=2, dtype=float) + 2.0 * sp.shear * de        <L 264>
    var_33 = &((var_sp).lam);
    var_35 = wp::load(var_33);
    var_34 = wp::mul(var_35, var_32);
    var_37 = wp::identity<2, wp::float32>();
    var_38 = wp::mul(var_34, var_37);
    var_39 = wp::add(var_25, var_38);
    var_41 = &((var_sp).shear);
    var_43 = wp::load(var_41);
    var_42 = wp::mul(var_40, var_43);
    var_44 = wp::mul(var_42, var_4);
    var_45 = wp::add(var_39, var_44);
    // trial = wp.vec4(sig2[0, 0], sig2[1, 1], 0.5 * (sig2[0, 1] + sig2[1, 0]), sig[3] + sp.lam * tr)       <L 265>
    var_48 = wp::extract(var_45, var_46, var_47);
    var_51 = wp::extract(var_45, var_49, var_50);
    var_55 = wp::extract(var_45, var_53, var_54);
    var_58 = wp::extract(var_45, var_56, var_57);
    var_59 = wp::add(var_55, var_58);
    var_60 = wp::mul(var_52, var_59);
    var_62 = wp::extract(var_11, var_61);
    var_63 = &((var_sp).lam);
    var_65 = wp::load(var_63);
    var_64 = wp::mul(var_65, var_32);
    var_66 = wp::add(var_62, var_64);
    var_67 = wp::vec_t<4, wp::float32>(var_48, var_51, var_60, var_66);
    // new_sig = plane_strain_return(trial, sp.sin_phi, sp.sin_psi, sp.k_mc, sp.tension, sp.lam / (2.0 * sp.shear))       <L 266>
    var_68 = &((var_sp).sin_phi);
    var_69 = &((var_sp).sin_psi);
    var_70 = &((var_sp).k_mc);
    var_71 = &((var_sp).tension);
    var_72 = &((var_sp).lam);
    var_74 = &((var_sp).shear);
    var_76 = wp::load(var_74);
    var_75 = wp::mul(var_73, var_76);
    var_78 = wp::load(var_72);
    var_77 = wp::div(var_78, var_75);
    var_80 = wp::load(var_68);
    var_81 = wp::load(var_69);
    var_82 = wp::load(var_70);
    var_83 = wp::load(var_71);
    var_79 = plane_strain_return_0(var_67, var_80, var_81, var_82, var_83, var_77);
    // stress[p] = new_sig                                                                    <L 267>
    wp::array_store(var_stress, var_p, var_79);
    // volume[p] = volume[p] * wp.determinant(wp.identity(n=2, dtype=float) + vel_grad * dt)       <L 268>
    var_84 = wp::address(var_volume, var_p);
    var_86 = wp::identity<2, wp::float32>();
    var_87 = wp::mul(var_vel_grad, var_dt);
    var_88 = wp::add(var_86, var_87);
    var_89 = wp::determinant(var_88);
    var_91 = wp::load(var_84);
    var_90 = wp::mul(var_91, var_89);
    wp::array_store(var_volume, var_p, var_90);
    // return new_sig                                                                         <L 269>
    return var_79;
}


// /work/main/src/matgns/mpm/kernels.py:231
static wp::mat_t<2, 2, wp::float32> particle_kernels__locals__velocity_gradient_0(
    wp::int32 var_p,
    wp::int32 var_s,
    wp::vec_t<2, wp::float32> var_x,
    GridSpec_2badfcc9 var_grid,
    wp::array_t<wp::vec_t<2, wp::float32>> var_grid_v)
{
    //---------
    // primal vars
    wp::vec_t<2, wp::float32> var_0;
    const wp::int32 var_1 = 0;
    wp::float32 var_2;
    const wp::int32 var_3 = 0;
    wp::vec_t<4, wp::float32> var_4;
    const wp::int32 var_5 = 1;
    wp::float32 var_6;
    wp::vec_t<4, wp::float32> var_7;
    const wp::int32 var_8 = 0;
    wp::float32 var_9;
    wp::vec_t<3, wp::float32> var_10;
    const wp::int32 var_11 = 1;
    wp::float32 var_12;
    wp::vec_t<3, wp::float32> var_13;
    const wp::int32 var_14 = 0;
    wp::float32 var_15;
    wp::int32 var_16;
    const wp::int32 var_17 = 0;
    wp::float32 var_18;
    wp::int32 var_19;
    const wp::float32 var_20 = 0.0;
    const wp::float32 var_21 = 0.0;
    const wp::float32 var_22 = 0.0;
    const wp::float32 var_23 = 0.0;
    wp::mat_t<2, 2, wp::float32> var_24;
    const wp::int32 var_25 = 0;
    const wp::int32 var_26 = 0;
    wp::float32 var_27;
    const wp::int32 var_28 = 1;
    wp::int32 var_29;
    wp::float32 var_30;
    wp::float32 var_31;
    const wp::int32 var_32 = 1;
    wp::int32 var_33;
    wp::float32 var_34;
    wp::float32 var_35;
    wp::float32 var_36;
    wp::vec_t<2, wp::float32> var_37;
    wp::float32* var_38;
    wp::vec_t<2, wp::float32> var_39;
    wp::float32 var_40;
    wp::int32 var_41;
    wp::int32 var_42;
    wp::int32 var_43;
    wp::vec_t<2, wp::float32>* var_44;
    wp::mat_t<2, 2, wp::float32> var_45;
    wp::vec_t<2, wp::float32> var_46;
    wp::mat_t<2, 2, wp::float32> var_47;
    const wp::int32 var_48 = 1;
    wp::float32 var_49;
    const wp::int32 var_50 = 1;
    wp::int32 var_51;
    wp::float32 var_52;
    wp::float32 var_53;
    const wp::int32 var_54 = 1;
    wp::int32 var_55;
    wp::float32 var_56;
    wp::float32 var_57;
    wp::float32 var_58;
    wp::vec_t<2, wp::float32> var_59;
    wp::float32* var_60;
    wp::vec_t<2, wp::float32> var_61;
    wp::float32 var_62;
    wp::int32 var_63;
    wp::int32 var_64;
    wp::int32 var_65;
    wp::vec_t<2, wp::float32>* var_66;
    wp::mat_t<2, 2, wp::float32> var_67;
    wp::vec_t<2, wp::float32> var_68;
    wp::mat_t<2, 2, wp::float32> var_69;
    const wp::int32 var_70 = 1;
    const wp::int32 var_71 = 0;
    wp::float32 var_72;
    const wp::int32 var_73 = 1;
    wp::int32 var_74;
    wp::float32 var_75;
    wp::float32 var_76;
    const wp::int32 var_77 = 1;
    wp::int32 var_78;
    wp::float32 var_79;
    wp::float32 var_80;
    wp::float32 var_81;
    wp::vec_t<2, wp::float32> var_82;
    wp::float32* var_83;
    wp::vec_t<2, wp::float32> var_84;
    wp::float32 var_85;
    wp::int32 var_86;
    wp::int32 var_87;
    wp::int32 var_88;
    wp::vec_t<2, wp::float32>* var_89;
    wp::mat_t<2, 2, wp::float32> var_90;
    wp::vec_t<2, wp::float32> var_91;
    wp::mat_t<2, 2, wp::float32> var_92;
    const wp::int32 var_93 = 1;
    wp::float32 var_94;
    const wp::int32 var_95 = 1;
    wp::int32 var_96;
    wp::float32 var_97;
    wp::float32 var_98;
    const wp::int32 var_99 = 1;
    wp::int32 var_100;
    wp::float32 var_101;
    wp::float32 var_102;
    wp::float32 var_103;
    wp::vec_t<2, wp::float32> var_104;
    wp::float32* var_105;
    wp::vec_t<2, wp::float32> var_106;
    wp::float32 var_107;
    wp::int32 var_108;
    wp::int32 var_109;
    wp::int32 var_110;
    wp::vec_t<2, wp::float32>* var_111;
    wp::mat_t<2, 2, wp::float32> var_112;
    wp::vec_t<2, wp::float32> var_113;
    wp::mat_t<2, 2, wp::float32> var_114;
    //---------
    // forward
    // def velocity_gradient(p: int, s: int, x: wp.vec2, grid: GridSpec, grid_v: wp.array(dtype=wp.vec2)) -> wp.mat22:       <L 232>
    // fx = grid_coord(x, grid)                                                               <L 233>
    var_0 = grid_coord_0(var_x, var_grid);
    // wx = shape_weights(fx[0], SHAPE)                                                       <L 234>
    var_2 = wp::extract(var_0, var_1);
    var_4 = shape_weights_0(var_2, var_3);
    // wy = shape_weights(fx[1], SHAPE)                                                       <L 235>
    var_6 = wp::extract(var_0, var_5);
    var_7 = shape_weights_0(var_6, var_3);
    // gx = shape_grads(fx[0], SHAPE)                                                         <L 236>
    var_9 = wp::extract(var_0, var_8);
    var_10 = shape_grads_0(var_9, var_3);
    // gy = shape_grads(fx[1], SHAPE)                                                         <L 237>
    var_12 = wp::extract(var_0, var_11);
    var_13 = shape_grads_0(var_12, var_3);
    // bx = int(wx[0])                                                                        <L 238>
    var_15 = wp::extract(var_4, var_14);
    var_16 = wp::int(var_15);
    // by = int(wy[0])                                                                        <L 239>
    var_18 = wp::extract(var_7, var_17);
    var_19 = wp::int(var_18);
    // vel_grad = wp.mat22(0.0, 0.0, 0.0, 0.0)                                                <L 240>
    var_24 = wp::mat_t<2, 2, wp::float32>(var_20, var_21, var_22, var_23);
    // for a in range(SUPPORT):                                                               <L 241>
    // for b in range(SUPPORT):                                                               <L 242>
    // grad = wp.vec2(gx[a] * wy[b + 1], wx[a + 1] * gy[b]) * grid.inv_dx                     <L 243>
    var_27 = wp::extract(var_10, var_25);
    var_29 = wp::add(var_26, var_28);
    var_30 = wp::extract(var_7, var_29);
    var_31 = wp::mul(var_27, var_30);
    var_33 = wp::add(var_25, var_32);
    var_34 = wp::extract(var_4, var_33);
    var_35 = wp::extract(var_13, var_26);
    var_36 = wp::mul(var_34, var_35);
    var_37 = wp::vec_t<2, wp::float32>(var_31, var_36);
    var_38 = &((var_grid).inv_dx);
    var_40 = wp::load(var_38);
    var_39 = wp::mul(var_37, var_40);
    // vel_grad = vel_grad + wp.outer(grid_v[node_index(s, bx + a, by + b, grid)], grad)       <L 244>
    var_41 = wp::add(var_16, var_25);
    var_42 = wp::add(var_19, var_26);
    var_43 = node_index_0(var_s, var_41, var_42, var_grid);
    var_44 = wp::address(var_grid_v, var_43);
    var_46 = wp::load(var_44);
    var_45 = wp::outer(var_46, var_39);
    var_47 = wp::add(var_24, var_45);
    // grad = wp.vec2(gx[a] * wy[b + 1], wx[a + 1] * gy[b]) * grid.inv_dx                     <L 243>
    var_49 = wp::extract(var_10, var_25);
    var_51 = wp::add(var_48, var_50);
    var_52 = wp::extract(var_7, var_51);
    var_53 = wp::mul(var_49, var_52);
    var_55 = wp::add(var_25, var_54);
    var_56 = wp::extract(var_4, var_55);
    var_57 = wp::extract(var_13, var_48);
    var_58 = wp::mul(var_56, var_57);
    var_59 = wp::vec_t<2, wp::float32>(var_53, var_58);
    var_60 = &((var_grid).inv_dx);
    var_62 = wp::load(var_60);
    var_61 = wp::mul(var_59, var_62);
    // vel_grad = vel_grad + wp.outer(grid_v[node_index(s, bx + a, by + b, grid)], grad)       <L 244>
    var_63 = wp::add(var_16, var_25);
    var_64 = wp::add(var_19, var_48);
    var_65 = node_index_0(var_s, var_63, var_64, var_grid);
    var_66 = wp::address(var_grid_v, var_65);
    var_68 = wp::load(var_66);
    var_67 = wp::outer(var_68, var_61);
    var_69 = wp::add(var_47, var_67);
    // for b in range(SUPPORT):                                                               <L 242>
    // grad = wp.vec2(gx[a] * wy[b + 1], wx[a + 1] * gy[b]) * grid.inv_dx                     <L 243>
    var_72 = wp::extract(var_10, var_70);
    var_74 = wp::add(var_71, var_73);
    var_75 = wp::extract(var_7, var_74);
    var_76 = wp::mul(var_72, var_75);
    var_78 = wp::add(var_70, var_77);
    var_79 = wp::extract(var_4, var_78);
    var_80 = wp::extract(var_13, var_71);
    var_81 = wp::mul(var_79, var_80);
    var_82 = wp::vec_t<2, wp::float32>(var_76, var_81);
    var_83 = &((var_grid).inv_dx);
    var_85 = wp::load(var_83);
    var_84 = wp::mul(var_82, var_85);
    // vel_grad = vel_grad + wp.outer(grid_v[node_index(s, bx + a, by + b, grid)], grad)       <L 244>
    var_86 = wp::add(var_16, var_70);
    var_87 = wp::add(var_19, var_71);
    var_88 = node_index_0(var_s, var_86, var_87, var_grid);
    var_89 = wp::address(var_grid_v, var_88);
    var_91 = wp::load(var_89);
    var_90 = wp::outer(var_91, var_84);
    var_92 = wp::add(var_69, var_90);
    // grad = wp.vec2(gx[a] * wy[b + 1], wx[a + 1] * gy[b]) * grid.inv_dx                     <L 243>
    var_94 = wp::extract(var_10, var_70);
    var_96 = wp::add(var_93, var_95);
    var_97 = wp::extract(var_7, var_96);
    var_98 = wp::mul(var_94, var_97);
    var_100 = wp::add(var_70, var_99);
    var_101 = wp::extract(var_4, var_100);
    var_102 = wp::extract(var_13, var_93);
    var_103 = wp::mul(var_101, var_102);
    var_104 = wp::vec_t<2, wp::float32>(var_98, var_103);
    var_105 = &((var_grid).inv_dx);
    var_107 = wp::load(var_105);
    var_106 = wp::mul(var_104, var_107);
    // vel_grad = vel_grad + wp.outer(grid_v[node_index(s, bx + a, by + b, grid)], grad)       <L 244>
    var_108 = wp::add(var_16, var_70);
    var_109 = wp::add(var_19, var_93);
    var_110 = node_index_0(var_s, var_108, var_109, var_grid);
    var_111 = wp::address(var_grid_v, var_110);
    var_113 = wp::load(var_111);
    var_112 = wp::outer(var_113, var_106);
    var_114 = wp::add(var_92, var_112);
    // return vel_grad                                                                        <L 245>
    return var_114;
}


// /work/main/src/matgns/mpm/kernels.py:79
static void adj_within_grid_0(
    wp::vec_t<2, wp::float32> var_x,
    GridSpec_2badfcc9 var_grid,
    wp::vec_t<2, wp::float32> & adj_x,
    GridSpec_2badfcc9 & adj_grid,
    bool & adj_ret)
{
    //---------
    // primal vars
    wp::int32* var_0;
    const wp::int32 var_1 = 1;
    wp::int32 var_2;
    wp::int32 var_3;
    wp::float32 var_4;
    wp::float32* var_5;
    wp::float32 var_6;
    wp::float32 var_7;
    bool var_8;
    const wp::int32 var_9 = 0;
    wp::float32 var_10;
    bool var_11;
    const wp::int32 var_12 = 0;
    wp::float32 var_13;
    wp::float32 var_14;
    bool var_15;
    const wp::int32 var_16 = 0;
    wp::float32 var_17;
    wp::float32* var_18;
    wp::float32 var_19;
    wp::float32 var_20;
    bool var_21;
    bool var_22;
    const wp::int32 var_23 = 1;
    wp::float32 var_24;
    bool var_25;
    const wp::int32 var_26 = 1;
    wp::float32 var_27;
    wp::float32 var_28;
    bool var_29;
    const wp::int32 var_30 = 1;
    wp::float32 var_31;
    wp::float32* var_32;
    wp::float32 var_33;
    wp::float32 var_34;
    bool var_35;
    bool var_36;
    //---------
    // dual vars
    wp::int32 adj_0 = {};
    wp::int32 adj_1 = {};
    wp::int32 adj_2 = {};
    wp::int32 adj_3 = {};
    wp::float32 adj_4 = {};
    wp::float32 adj_5 = {};
    wp::float32 adj_6 = {};
    wp::float32 adj_7 = {};
    bool adj_8 = {};
    wp::int32 adj_9 = {};
    wp::float32 adj_10 = {};
    bool adj_11 = {};
    wp::int32 adj_12 = {};
    wp::float32 adj_13 = {};
    wp::float32 adj_14 = {};
    bool adj_15 = {};
    wp::int32 adj_16 = {};
    wp::float32 adj_17 = {};
    wp::float32 adj_18 = {};
    wp::float32 adj_19 = {};
    wp::float32 adj_20 = {};
    bool adj_21 = {};
    bool adj_22 = {};
    wp::int32 adj_23 = {};
    wp::float32 adj_24 = {};
    bool adj_25 = {};
    wp::int32 adj_26 = {};
    wp::float32 adj_27 = {};
    wp::float32 adj_28 = {};
    bool adj_29 = {};
    wp::int32 adj_30 = {};
    wp::float32 adj_31 = {};
    wp::float32 adj_32 = {};
    wp::float32 adj_33 = {};
    wp::float32 adj_34 = {};
    bool adj_35 = {};
    bool adj_36 = {};
    //---------
    // forward
    // def within_grid(x: wp.vec2, grid: GridSpec) -> bool:                                   <L 80>
    // margin = float(grid.pad - 1) * grid.dx                                                 <L 82>
    var_0 = &((var_grid).pad);
    var_3 = wp::load(var_0);
    var_2 = wp::sub(var_3, var_1);
    var_4 = wp::float(var_2);
    var_5 = &((var_grid).dx);
    var_7 = wp::load(var_5);
    var_6 = wp::mul(var_4, var_7);
    // ok_x = wp.isfinite(x[0]) and x[0] >= -margin and x[0] <= grid.length_x + margin        <L 83>
    var_10 = wp::extract(var_x, var_9);
    var_11 = wp::isfinite(var_10);
    var_8 = var_11;
    if (var_8) {
        var_13 = wp::extract(var_x, var_12);
        var_14 = wp::neg(var_6);
        var_15 = (var_13 >= var_14);
        var_8 = var_8 && var_15;
    }
    if (var_8) {
        var_17 = wp::extract(var_x, var_16);
        var_18 = &((var_grid).length_x);
        var_20 = wp::load(var_18);
        var_19 = wp::add(var_20, var_6);
        var_21 = (var_17 <= var_19);
        var_8 = var_8 && var_21;
    }
    // ok_y = wp.isfinite(x[1]) and x[1] >= -margin and x[1] <= grid.length_y + margin        <L 84>
    var_24 = wp::extract(var_x, var_23);
    var_25 = wp::isfinite(var_24);
    var_22 = var_25;
    if (var_22) {
        var_27 = wp::extract(var_x, var_26);
        var_28 = wp::neg(var_6);
        var_29 = (var_27 >= var_28);
        var_22 = var_22 && var_29;
    }
    if (var_22) {
        var_31 = wp::extract(var_x, var_30);
        var_32 = &((var_grid).length_y);
        var_34 = wp::load(var_32);
        var_33 = wp::add(var_34, var_6);
        var_35 = (var_31 <= var_33);
        var_22 = var_22 && var_35;
    }
    // return ok_x and ok_y                                                                   <L 85>
    var_36 = var_8;
    if (var_36) {
        var_36 = var_36 && var_22;
    }
    goto label0;
    //---------
    // reverse
    label0:;
    adj_36 += adj_ret;
    if (var_36) {
    }
    // adj: return ok_x and ok_y                                                              <L 85>
    if (var_22) {
        wp::adj_add(var_34, var_6, adj_32, adj_6, adj_33);
        adj_grid.length_y += adj_32;
        wp::adj_extract(var_x, var_30, adj_x, adj_30, adj_31);
    }
    if (var_22) {
        wp::adj_neg(var_6, adj_6, adj_28);
        wp::adj_extract(var_x, var_26, adj_x, adj_26, adj_27);
    }
    wp::adj_extract(var_x, var_23, adj_x, adj_23, adj_24);
    // adj: ok_y = wp.isfinite(x[1]) and x[1] >= -margin and x[1] <= grid.length_y + margin   <L 84>
    if (var_8) {
        wp::adj_add(var_20, var_6, adj_18, adj_6, adj_19);
        adj_grid.length_x += adj_18;
        wp::adj_extract(var_x, var_16, adj_x, adj_16, adj_17);
    }
    if (var_8) {
        wp::adj_neg(var_6, adj_6, adj_14);
        wp::adj_extract(var_x, var_12, adj_x, adj_12, adj_13);
    }
    wp::adj_extract(var_x, var_9, adj_x, adj_9, adj_10);
    // adj: ok_x = wp.isfinite(x[0]) and x[0] >= -margin and x[0] <= grid.length_x + margin   <L 83>
    wp::adj_mul(var_4, var_7, adj_4, adj_5, adj_6);
    adj_grid.dx += adj_5;
    wp::adj_float(var_2, adj_2, adj_4);
    wp::adj_sub(var_3, var_1, adj_0, adj_1, adj_2);
    adj_grid.pad = adj_0;
    // adj: margin = float(grid.pad - 1) * grid.dx                                            <L 82>
    // adj: def within_grid(x: wp.vec2, grid: GridSpec) -> bool:                              <L 80>
    return;
}


// /work/main/src/matgns/mpm/kernels.py:88
static void adj_grid_coord_0(
    wp::vec_t<2, wp::float32> var_x,
    GridSpec_2badfcc9 var_grid,
    wp::vec_t<2, wp::float32> & adj_x,
    GridSpec_2badfcc9 & adj_grid,
    wp::vec_t<2, wp::float32> & adj_ret)
{
    //---------
    // primal vars
    const wp::int32 var_0 = 0;
    wp::float32 var_1;
    wp::float32* var_2;
    wp::float32 var_3;
    wp::float32 var_4;
    wp::int32* var_5;
    wp::float32 var_6;
    wp::int32 var_7;
    wp::float32 var_8;
    const wp::int32 var_9 = 1;
    wp::float32 var_10;
    wp::float32* var_11;
    wp::float32 var_12;
    wp::float32 var_13;
    wp::int32* var_14;
    wp::float32 var_15;
    wp::int32 var_16;
    wp::float32 var_17;
    wp::vec_t<2, wp::float32> var_18;
    //---------
    // dual vars
    wp::int32 adj_0 = {};
    wp::float32 adj_1 = {};
    wp::float32 adj_2 = {};
    wp::float32 adj_3 = {};
    wp::float32 adj_4 = {};
    wp::int32 adj_5 = {};
    wp::float32 adj_6 = {};
    wp::int32 adj_7 = {};
    wp::float32 adj_8 = {};
    wp::int32 adj_9 = {};
    wp::float32 adj_10 = {};
    wp::float32 adj_11 = {};
    wp::float32 adj_12 = {};
    wp::float32 adj_13 = {};
    wp::int32 adj_14 = {};
    wp::float32 adj_15 = {};
    wp::int32 adj_16 = {};
    wp::float32 adj_17 = {};
    wp::vec_t<2, wp::float32> adj_18 = {};
    //---------
    // forward
    // def grid_coord(x: wp.vec2, grid: GridSpec) -> wp.vec2:                                 <L 89>
    // return wp.vec2(x[0] * grid.inv_dx + float(grid.pad), x[1] * grid.inv_dx + float(grid.pad))       <L 90>
    var_1 = wp::extract(var_x, var_0);
    var_2 = &((var_grid).inv_dx);
    var_4 = wp::load(var_2);
    var_3 = wp::mul(var_1, var_4);
    var_5 = &((var_grid).pad);
    var_7 = wp::load(var_5);
    var_6 = wp::float(var_7);
    var_8 = wp::add(var_3, var_6);
    var_10 = wp::extract(var_x, var_9);
    var_11 = &((var_grid).inv_dx);
    var_13 = wp::load(var_11);
    var_12 = wp::mul(var_10, var_13);
    var_14 = &((var_grid).pad);
    var_16 = wp::load(var_14);
    var_15 = wp::float(var_16);
    var_17 = wp::add(var_12, var_15);
    var_18 = wp::vec_t<2, wp::float32>(var_8, var_17);
    goto label0;
    //---------
    // reverse
    label0:;
    adj_18 += adj_ret;
    wp::adj_vec_t(var_8, var_17, adj_8, adj_17, adj_18);
    wp::adj_add(var_12, var_15, adj_12, adj_15, adj_17);
    wp::adj_float(var_16, adj_14, adj_15);
    adj_grid.pad = adj_14;
    wp::adj_mul(var_10, var_13, adj_10, adj_11, adj_12);
    adj_grid.inv_dx += adj_11;
    wp::adj_extract(var_x, var_9, adj_x, adj_9, adj_10);
    wp::adj_add(var_3, var_6, adj_3, adj_6, adj_8);
    wp::adj_float(var_7, adj_5, adj_6);
    adj_grid.pad = adj_5;
    wp::adj_mul(var_1, var_4, adj_1, adj_2, adj_3);
    adj_grid.inv_dx += adj_2;
    wp::adj_extract(var_x, var_0, adj_x, adj_0, adj_1);
    // adj: return wp.vec2(x[0] * grid.inv_dx + float(grid.pad), x[1] * grid.inv_dx + float(grid.pad))  <L 90>
    // adj: def grid_coord(x: wp.vec2, grid: GridSpec) -> wp.vec2:                            <L 89>
    return;
}


// /work/main/src/matgns/mpm/kernels.py:52
static void adj_shape_weights_0(
    wp::float32 var_fx,
    wp::int32 var_shape,
    wp::float32 & adj_fx,
    wp::int32 & adj_shape,
    wp::vec_t<4, wp::float32> & adj_ret)
{
    //---------
    // primal vars
    const wp::int32 var_0 = 0;
    bool var_1;
    wp::float32 var_2;
    wp::float32 var_3;
    const wp::float32 var_4 = 1.0;
    wp::float32 var_5;
    const wp::float32 var_6 = 0.0;
    wp::vec_t<4, wp::float32> var_7;
    const wp::float32 var_8 = 0.5;
    wp::float32 var_9;
    wp::float32 var_10;
    wp::float32 var_11;
    const wp::float32 var_12 = 0.5;
    const wp::float32 var_13 = 1.5;
    wp::float32 var_14;
    wp::float32 var_15;
    const wp::float32 var_16 = 1.5;
    wp::float32 var_17;
    wp::float32 var_18;
    const wp::float32 var_19 = 0.75;
    const wp::float32 var_20 = 1.0;
    wp::float32 var_21;
    const wp::float32 var_22 = 1.0;
    wp::float32 var_23;
    wp::float32 var_24;
    wp::float32 var_25;
    const wp::float32 var_26 = 0.5;
    const wp::float32 var_27 = 0.5;
    wp::float32 var_28;
    wp::float32 var_29;
    const wp::float32 var_30 = 0.5;
    wp::float32 var_31;
    wp::float32 var_32;
    wp::vec_t<4, wp::float32> var_33;
    //---------
    // dual vars
    wp::int32 adj_0 = {};
    bool adj_1 = {};
    wp::float32 adj_2 = {};
    wp::float32 adj_3 = {};
    wp::float32 adj_4 = {};
    wp::float32 adj_5 = {};
    wp::float32 adj_6 = {};
    wp::vec_t<4, wp::float32> adj_7 = {};
    wp::float32 adj_8 = {};
    wp::float32 adj_9 = {};
    wp::float32 adj_10 = {};
    wp::float32 adj_11 = {};
    wp::float32 adj_12 = {};
    wp::float32 adj_13 = {};
    wp::float32 adj_14 = {};
    wp::float32 adj_15 = {};
    wp::float32 adj_16 = {};
    wp::float32 adj_17 = {};
    wp::float32 adj_18 = {};
    wp::float32 adj_19 = {};
    wp::float32 adj_20 = {};
    wp::float32 adj_21 = {};
    wp::float32 adj_22 = {};
    wp::float32 adj_23 = {};
    wp::float32 adj_24 = {};
    wp::float32 adj_25 = {};
    wp::float32 adj_26 = {};
    wp::float32 adj_27 = {};
    wp::float32 adj_28 = {};
    wp::float32 adj_29 = {};
    wp::float32 adj_30 = {};
    wp::float32 adj_31 = {};
    wp::float32 adj_32 = {};
    wp::vec_t<4, wp::float32> adj_33 = {};
    //---------
    // forward
    // def shape_weights(fx: float, shape: int) -> wp.vec4:                                   <L 53>
    // if shape == LINEAR:                                                                    <L 55>
    var_1 = (var_shape == var_0);
    if (var_1) {
        // base = wp.floor(fx)                                                                <L 56>
        var_2 = wp::floor(var_fx);
        // fr = fx - base                                                                     <L 57>
        var_3 = wp::sub(var_fx, var_2);
        // return wp.vec4(base, 1.0 - fr, fr, 0.0)                                            <L 58>
        var_5 = wp::sub(var_4, var_3);
        var_7 = wp::vec_t<4, wp::float32>(var_2, var_5, var_3, var_6);
        goto label0;
    }
    // base = wp.floor(fx - 0.5)                                                              <L 59>
    var_9 = wp::sub(var_fx, var_8);
    var_10 = wp::floor(var_9);
    // fr = fx - base                                                                         <L 60>
    var_11 = wp::sub(var_fx, var_10);
    // return wp.vec4(base, 0.5 * (1.5 - fr) * (1.5 - fr), 0.75 - (fr - 1.0) * (fr - 1.0), 0.5 * (fr - 0.5) * (fr - 0.5))       <L 61>
    var_14 = wp::sub(var_13, var_11);
    var_15 = wp::mul(var_12, var_14);
    var_17 = wp::sub(var_16, var_11);
    var_18 = wp::mul(var_15, var_17);
    var_21 = wp::sub(var_11, var_20);
    var_23 = wp::sub(var_11, var_22);
    var_24 = wp::mul(var_21, var_23);
    var_25 = wp::sub(var_19, var_24);
    var_28 = wp::sub(var_11, var_27);
    var_29 = wp::mul(var_26, var_28);
    var_31 = wp::sub(var_11, var_30);
    var_32 = wp::mul(var_29, var_31);
    var_33 = wp::vec_t<4, wp::float32>(var_10, var_18, var_25, var_32);
    goto label1;
    //---------
    // reverse
    label1:;
    adj_33 += adj_ret;
    wp::adj_vec_t(var_10, var_18, var_25, var_32, adj_10, adj_18, adj_25, adj_32, adj_33);
    wp::adj_mul(var_29, var_31, adj_29, adj_31, adj_32);
    wp::adj_sub(var_11, var_30, adj_11, adj_30, adj_31);
    wp::adj_mul(var_26, var_28, adj_26, adj_28, adj_29);
    wp::adj_sub(var_11, var_27, adj_11, adj_27, adj_28);
    wp::adj_sub(var_19, var_24, adj_19, adj_24, adj_25);
    wp::adj_mul(var_21, var_23, adj_21, adj_23, adj_24);
    wp::adj_sub(var_11, var_22, adj_11, adj_22, adj_23);
    wp::adj_sub(var_11, var_20, adj_11, adj_20, adj_21);
    wp::adj_mul(var_15, var_17, adj_15, adj_17, adj_18);
    wp::adj_sub(var_16, var_11, adj_16, adj_11, adj_17);
    wp::adj_mul(var_12, var_14, adj_12, adj_14, adj_15);
    wp::adj_sub(var_13, var_11, adj_13, adj_11, adj_14);
    // adj: return wp.vec4(base, 0.5 * (1.5 - fr) * (1.5 - fr), 0.75 - (fr - 1.0) * (fr - 1.0), 0.5 * (fr - 0.5) * (fr - 0.5))  <L 61>
    wp::adj_sub(var_fx, var_10, adj_fx, adj_10, adj_11);
    // adj: fr = fx - base                                                                    <L 60>
    wp::adj_sub(var_fx, var_8, adj_fx, adj_8, adj_9);
    // adj: base = wp.floor(fx - 0.5)                                                         <L 59>
    if (var_1) {
        label0:;
        adj_7 += adj_ret;
        wp::adj_vec_t(var_2, var_5, var_3, var_6, adj_2, adj_5, adj_3, adj_6, adj_7);
        wp::adj_sub(var_4, var_3, adj_4, adj_3, adj_5);
        // adj: return wp.vec4(base, 1.0 - fr, fr, 0.0)                                       <L 58>
        wp::adj_sub(var_fx, var_2, adj_fx, adj_2, adj_3);
        // adj: fr = fx - base                                                                <L 57>
        // adj: base = wp.floor(fx)                                                           <L 56>
    }
    // adj: if shape == LINEAR:                                                               <L 55>
    // adj: def shape_weights(fx: float, shape: int) -> wp.vec4:                              <L 53>
    return;
}


// /work/main/src/matgns/mpm/kernels.py:64
static void adj_shape_grads_0(
    wp::float32 var_fx,
    wp::int32 var_shape,
    wp::float32 & adj_fx,
    wp::int32 & adj_shape,
    wp::vec_t<3, wp::float32> & adj_ret)
{
    //---------
    // primal vars
    const wp::int32 var_0 = 0;
    bool var_1;
    const wp::float32 var_2 = -1.0;
    const wp::float32 var_3 = 1.0;
    const wp::float32 var_4 = 0.0;
    wp::vec_t<3, wp::float32> var_5;
    const wp::float32 var_6 = 0.5;
    wp::float32 var_7;
    wp::float32 var_8;
    wp::float32 var_9;
    const wp::float32 var_10 = 1.5;
    wp::float32 var_11;
    const wp::float32 var_12 = -2.0;
    const wp::float32 var_13 = 1.0;
    wp::float32 var_14;
    wp::float32 var_15;
    const wp::float32 var_16 = 0.5;
    wp::float32 var_17;
    wp::vec_t<3, wp::float32> var_18;
    //---------
    // dual vars
    wp::int32 adj_0 = {};
    bool adj_1 = {};
    wp::float32 adj_2 = {};
    wp::float32 adj_3 = {};
    wp::float32 adj_4 = {};
    wp::vec_t<3, wp::float32> adj_5 = {};
    wp::float32 adj_6 = {};
    wp::float32 adj_7 = {};
    wp::float32 adj_8 = {};
    wp::float32 adj_9 = {};
    wp::float32 adj_10 = {};
    wp::float32 adj_11 = {};
    wp::float32 adj_12 = {};
    wp::float32 adj_13 = {};
    wp::float32 adj_14 = {};
    wp::float32 adj_15 = {};
    wp::float32 adj_16 = {};
    wp::float32 adj_17 = {};
    wp::vec_t<3, wp::float32> adj_18 = {};
    //---------
    // forward
    // def shape_grads(fx: float, shape: int) -> wp.vec3:                                     <L 65>
    // if shape == LINEAR:                                                                    <L 67>
    var_1 = (var_shape == var_0);
    if (var_1) {
        // return wp.vec3(-1.0, 1.0, 0.0)                                                     <L 68>
        var_5 = wp::vec_t<3, wp::float32>(var_2, var_3, var_4);
        goto label0;
    }
    // base = wp.floor(fx - 0.5)                                                              <L 69>
    var_7 = wp::sub(var_fx, var_6);
    var_8 = wp::floor(var_7);
    // fr = fx - base                                                                         <L 70>
    var_9 = wp::sub(var_fx, var_8);
    // return wp.vec3(fr - 1.5, -2.0 * (fr - 1.0), fr - 0.5)                                  <L 71>
    var_11 = wp::sub(var_9, var_10);
    var_14 = wp::sub(var_9, var_13);
    var_15 = wp::mul(var_12, var_14);
    var_17 = wp::sub(var_9, var_16);
    var_18 = wp::vec_t<3, wp::float32>(var_11, var_15, var_17);
    goto label1;
    //---------
    // reverse
    label1:;
    adj_18 += adj_ret;
    wp::adj_vec_t(var_11, var_15, var_17, adj_11, adj_15, adj_17, adj_18);
    wp::adj_sub(var_9, var_16, adj_9, adj_16, adj_17);
    wp::adj_mul(var_12, var_14, adj_12, adj_14, adj_15);
    wp::adj_sub(var_9, var_13, adj_9, adj_13, adj_14);
    wp::adj_sub(var_9, var_10, adj_9, adj_10, adj_11);
    // adj: return wp.vec3(fr - 1.5, -2.0 * (fr - 1.0), fr - 0.5)                             <L 71>
    wp::adj_sub(var_fx, var_8, adj_fx, adj_8, adj_9);
    // adj: fr = fx - base                                                                    <L 70>
    wp::adj_sub(var_fx, var_6, adj_fx, adj_6, adj_7);
    // adj: base = wp.floor(fx - 0.5)                                                         <L 69>
    if (var_1) {
        label0:;
        adj_5 += adj_ret;
        wp::adj_vec_t(var_2, var_3, var_4, adj_2, adj_3, adj_4, adj_5);
        // adj: return wp.vec3(-1.0, 1.0, 0.0)                                                <L 68>
    }
    // adj: if shape == LINEAR:                                                               <L 67>
    // adj: def shape_grads(fx: float, shape: int) -> wp.vec3:                                <L 65>
    return;
}


// /work/main/src/matgns/mpm/kernels.py:74
static void adj_node_index_0(
    wp::int32 var_scene,
    wp::int32 var_i,
    wp::int32 var_j,
    GridSpec_2badfcc9 var_grid,
    wp::int32 & adj_scene,
    wp::int32 & adj_i,
    wp::int32 & adj_j,
    GridSpec_2badfcc9 & adj_grid,
    wp::int32 & adj_ret)
{
    //---------
    // primal vars
    wp::int32* var_0;
    wp::int32 var_1;
    wp::int32 var_2;
    wp::int32 var_3;
    wp::int32* var_4;
    wp::int32 var_5;
    wp::int32 var_6;
    wp::int32 var_7;
    //---------
    // dual vars
    wp::int32 adj_0 = {};
    wp::int32 adj_1 = {};
    wp::int32 adj_2 = {};
    wp::int32 adj_3 = {};
    wp::int32 adj_4 = {};
    wp::int32 adj_5 = {};
    wp::int32 adj_6 = {};
    wp::int32 adj_7 = {};
    //---------
    // forward
    // def node_index(scene: int, i: int, j: int, grid: GridSpec) -> int:                     <L 75>
    // return (scene * grid.nx + i) * grid.ny + j                                             <L 76>
    var_0 = &((var_grid).nx);
    var_2 = wp::load(var_0);
    var_1 = wp::mul(var_scene, var_2);
    var_3 = wp::add(var_1, var_i);
    var_4 = &((var_grid).ny);
    var_6 = wp::load(var_4);
    var_5 = wp::mul(var_3, var_6);
    var_7 = wp::add(var_5, var_j);
    goto label0;
    //---------
    // reverse
    label0:;
    adj_7 += adj_ret;
    wp::adj_add(var_5, var_j, adj_5, adj_j, adj_7);
    wp::adj_mul(var_3, var_6, adj_3, adj_4, adj_5);
    adj_grid.ny = adj_4;
    wp::adj_add(var_1, var_i, adj_1, adj_i, adj_3);
    wp::adj_mul(var_scene, var_2, adj_scene, adj_0, adj_1);
    adj_grid.nx = adj_0;
    // adj: return (scene * grid.nx + i) * grid.ny + j                                        <L 76>
    // adj: def node_index(scene: int, i: int, j: int, grid: GridSpec) -> int:                <L 75>
    return;
}


// /work/main/src/matgns/mpm/return_mapping.py:80
static void adj_sort_desc_0(
    wp::vec_t<3, wp::float64> var_s,
    wp::vec_t<3, wp::float64> & adj_s,
    wp::vec_t<3, wp::float64> & adj_ret)
{
    //---------
    // primal vars
    const wp::int32 var_0 = 0;
    wp::float64 var_1;
    const wp::int32 var_2 = 1;
    wp::float64 var_3;
    const wp::int32 var_4 = 2;
    wp::float64 var_5;
    bool var_6;
    wp::float64 var_7;
    wp::float64 var_8;
    wp::float64 var_9;
    wp::float64 var_10;
    wp::float64 var_11;
    bool var_12;
    wp::float64 var_13;
    wp::float64 var_14;
    wp::float64 var_15;
    wp::float64 var_16;
    wp::float64 var_17;
    wp::float64 var_18;
    bool var_19;
    wp::float64 var_20;
    wp::float64 var_21;
    wp::float64 var_22;
    wp::float64 var_23;
    wp::float64 var_24;
    wp::float64 var_25;
    wp::vec_t<3, wp::float64> var_26;
    //---------
    // dual vars
    wp::int32 adj_0 = {};
    wp::float64 adj_1 = {};
    wp::int32 adj_2 = {};
    wp::float64 adj_3 = {};
    wp::int32 adj_4 = {};
    wp::float64 adj_5 = {};
    bool adj_6 = {};
    wp::float64 adj_7 = {};
    wp::float64 adj_8 = {};
    wp::float64 adj_9 = {};
    wp::float64 adj_10 = {};
    wp::float64 adj_11 = {};
    bool adj_12 = {};
    wp::float64 adj_13 = {};
    wp::float64 adj_14 = {};
    wp::float64 adj_15 = {};
    wp::float64 adj_16 = {};
    wp::float64 adj_17 = {};
    wp::float64 adj_18 = {};
    bool adj_19 = {};
    wp::float64 adj_20 = {};
    wp::float64 adj_21 = {};
    wp::float64 adj_22 = {};
    wp::float64 adj_23 = {};
    wp::float64 adj_24 = {};
    wp::float64 adj_25 = {};
    wp::vec_t<3, wp::float64> adj_26 = {};
    //---------
    // forward
    // def sort_desc(s: wp.vec3d) -> wp.vec3d:                                                <L 81>
    // a = s[0]                                                                               <L 82>
    var_1 = wp::extract(var_s, var_0);
    // b = s[1]                                                                               <L 83>
    var_3 = wp::extract(var_s, var_2);
    // c = s[2]                                                                               <L 84>
    var_5 = wp::extract(var_s, var_4);
    // if a < b:                                                                              <L 85>
    var_6 = (var_1 < var_3);
    if (var_6) {
        // tmp = a                                                                            <L 86>
        var_7 = wp::copy(var_1);
        // a = b                                                                              <L 87>
        var_8 = wp::copy(var_3);
        // b = tmp                                                                            <L 88>
        var_9 = wp::copy(var_7);
    }
    var_10 = wp::where(var_6, var_8, var_1);
    var_11 = wp::where(var_6, var_9, var_3);
    // if b < c:                                                                              <L 89>
    var_12 = (var_11 < var_5);
    if (var_12) {
        // tmp = b                                                                            <L 90>
        var_13 = wp::copy(var_11);
        // b = c                                                                              <L 91>
        var_14 = wp::copy(var_5);
        // c = tmp                                                                            <L 92>
        var_15 = wp::copy(var_13);
    }
    var_16 = wp::where(var_12, var_14, var_11);
    var_17 = wp::where(var_12, var_15, var_5);
    var_18 = wp::where(var_12, var_13, var_7);
    // if a < b:                                                                              <L 93>
    var_19 = (var_10 < var_16);
    if (var_19) {
        // tmp = a                                                                            <L 94>
        var_20 = wp::copy(var_10);
        // a = b                                                                              <L 95>
        var_21 = wp::copy(var_16);
        // b = tmp                                                                            <L 96>
        var_22 = wp::copy(var_20);
    }
    var_23 = wp::where(var_19, var_21, var_10);
    var_24 = wp::where(var_19, var_22, var_16);
    var_25 = wp::where(var_19, var_20, var_18);
    // return wp.vec3d(a, b, c)                                                               <L 97>
    var_26 = wp::vec_t<3, wp::float64>(var_23, var_24, var_17);
    goto label0;
    //---------
    // reverse
    label0:;
    adj_26 += adj_ret;
    wp::adj_vec_t(var_23, var_24, var_17, adj_23, adj_24, adj_17, adj_26);
    // adj: return wp.vec3d(a, b, c)                                                          <L 97>
    wp::adj_where(var_19, var_20, var_18, adj_19, adj_20, adj_18, adj_25);
    wp::adj_where(var_19, var_22, var_16, adj_19, adj_22, adj_16, adj_24);
    wp::adj_where(var_19, var_21, var_10, adj_19, adj_21, adj_10, adj_23);
    if (var_19) {
        wp::adj_copy(var_20, adj_20, adj_22);
        // adj: b = tmp                                                                       <L 96>
        wp::adj_copy(var_16, adj_16, adj_21);
        // adj: a = b                                                                         <L 95>
        wp::adj_copy(var_10, adj_10, adj_20);
        // adj: tmp = a                                                                       <L 94>
    }
    // adj: if a < b:                                                                         <L 93>
    wp::adj_where(var_12, var_13, var_7, adj_12, adj_13, adj_7, adj_18);
    wp::adj_where(var_12, var_15, var_5, adj_12, adj_15, adj_5, adj_17);
    wp::adj_where(var_12, var_14, var_11, adj_12, adj_14, adj_11, adj_16);
    if (var_12) {
        wp::adj_copy(var_13, adj_13, adj_15);
        // adj: c = tmp                                                                       <L 92>
        wp::adj_copy(var_5, adj_5, adj_14);
        // adj: b = c                                                                         <L 91>
        wp::adj_copy(var_11, adj_11, adj_13);
        // adj: tmp = b                                                                       <L 90>
    }
    // adj: if b < c:                                                                         <L 89>
    wp::adj_where(var_6, var_9, var_3, adj_6, adj_9, adj_3, adj_11);
    wp::adj_where(var_6, var_8, var_1, adj_6, adj_8, adj_1, adj_10);
    if (var_6) {
        wp::adj_copy(var_7, adj_7, adj_9);
        // adj: b = tmp                                                                       <L 88>
        wp::adj_copy(var_3, adj_3, adj_8);
        // adj: a = b                                                                         <L 87>
        wp::adj_copy(var_1, adj_1, adj_7);
        // adj: tmp = a                                                                       <L 86>
    }
    // adj: if a < b:                                                                         <L 85>
    wp::adj_extract(var_s, var_4, adj_s, adj_4, adj_5);
    // adj: c = s[2]                                                                          <L 84>
    wp::adj_extract(var_s, var_2, adj_s, adj_2, adj_3);
    // adj: b = s[1]                                                                          <L 83>
    wp::adj_extract(var_s, var_0, adj_s, adj_0, adj_1);
    // adj: a = s[0]                                                                          <L 82>
    // adj: def sort_desc(s: wp.vec3d) -> wp.vec3d:                                           <L 81>
    return;
}


// /work/main/src/matgns/mpm/return_mapping.py:100
static void adj_yield_value_0(
    wp::vec_t<3, wp::float64> var_s,
    wp::float64 var_sin_phi,
    wp::float64 var_k_mc,
    wp::float64 var_t,
    wp::vec_t<3, wp::float64> & adj_s,
    wp::float64 & adj_sin_phi,
    wp::float64 & adj_k_mc,
    wp::float64 & adj_t,
    wp::float64 & adj_ret)
{
    //---------
    // primal vars
    wp::vec_t<3, wp::float64> var_0;
    const wp::int32 var_1 = 0;
    wp::float64 var_2;
    const wp::int32 var_3 = 2;
    wp::float64 var_4;
    wp::float64 var_5;
    const wp::int32 var_6 = 0;
    wp::float64 var_7;
    const wp::int32 var_8 = 2;
    wp::float64 var_9;
    wp::float64 var_10;
    wp::float64 var_11;
    wp::float64 var_12;
    wp::float64 var_13;
    const wp::int32 var_14 = 0;
    wp::float64 var_15;
    wp::float64 var_16;
    wp::float64 var_17;
    //---------
    // dual vars
    wp::vec_t<3, wp::float64> adj_0 = {};
    wp::int32 adj_1 = {};
    wp::float64 adj_2 = {};
    wp::int32 adj_3 = {};
    wp::float64 adj_4 = {};
    wp::float64 adj_5 = {};
    wp::int32 adj_6 = {};
    wp::float64 adj_7 = {};
    wp::int32 adj_8 = {};
    wp::float64 adj_9 = {};
    wp::float64 adj_10 = {};
    wp::float64 adj_11 = {};
    wp::float64 adj_12 = {};
    wp::float64 adj_13 = {};
    wp::int32 adj_14 = {};
    wp::float64 adj_15 = {};
    wp::float64 adj_16 = {};
    wp::float64 adj_17 = {};
    //---------
    // forward
    // def yield_value(s: wp.vec3d, sin_phi: wp.float64, k_mc: wp.float64, t: wp.float64) -> wp.float64:       <L 101>
    // q = sort_desc(s)                                                                       <L 103>
    var_0 = sort_desc_0(var_s);
    // f_mc = (q[0] - q[2]) + (q[0] + q[2]) * sin_phi - k_mc                                  <L 104>
    var_2 = wp::extract(var_0, var_1);
    var_4 = wp::extract(var_0, var_3);
    var_5 = wp::sub(var_2, var_4);
    var_7 = wp::extract(var_0, var_6);
    var_9 = wp::extract(var_0, var_8);
    var_10 = wp::add(var_7, var_9);
    var_11 = wp::mul(var_10, var_sin_phi);
    var_12 = wp::add(var_5, var_11);
    var_13 = wp::sub(var_12, var_k_mc);
    // f_t = q[0] - t                                                                         <L 105>
    var_15 = wp::extract(var_0, var_14);
    var_16 = wp::sub(var_15, var_t);
    // return wp.max(f_mc, f_t)                                                               <L 106>
    var_17 = wp::max(var_13, var_16);
    goto label0;
    //---------
    // reverse
    label0:;
    adj_17 += adj_ret;
    wp::adj_max(var_13, var_16, adj_13, adj_16, adj_17);
    // adj: return wp.max(f_mc, f_t)                                                          <L 106>
    wp::adj_sub(var_15, var_t, adj_15, adj_t, adj_16);
    wp::adj_extract(var_0, var_14, adj_0, adj_14, adj_15);
    // adj: f_t = q[0] - t                                                                    <L 105>
    wp::adj_sub(var_12, var_k_mc, adj_12, adj_k_mc, adj_13);
    wp::adj_add(var_5, var_11, adj_5, adj_11, adj_12);
    wp::adj_mul(var_10, var_sin_phi, adj_10, adj_sin_phi, adj_11);
    wp::adj_add(var_7, var_9, adj_7, adj_9, adj_10);
    wp::adj_extract(var_0, var_8, adj_0, adj_8, adj_9);
    wp::adj_extract(var_0, var_6, adj_0, adj_6, adj_7);
    wp::adj_sub(var_2, var_4, adj_2, adj_4, adj_5);
    wp::adj_extract(var_0, var_3, adj_0, adj_3, adj_4);
    wp::adj_extract(var_0, var_1, adj_0, adj_1, adj_2);
    // adj: f_mc = (q[0] - q[2]) + (q[0] + q[2]) * sin_phi - k_mc                             <L 104>
    adj_sort_desc_0(var_s, adj_s, adj_0);
    // adj: q = sort_desc(s)                                                                  <L 103>
    // adj: def yield_value(s: wp.vec3d, sin_phi: wp.float64, k_mc: wp.float64, t: wp.float64) -> wp.float64:  <L 101>
    return;
}


// /work/main/src/matgns/mpm/return_mapping.py:48
static void adj_plane_normal_0(
    wp::int32 var_i,
    wp::float64 var_s,
    wp::int32 & adj_i,
    wp::float64 & adj_s,
    wp::vec_t<3, wp::float64> & adj_ret)
{
    //---------
    // primal vars
    wp::float64 var_0;
    wp::float64 var_1;
    const wp::int32 var_2 = 0;
    bool var_3;
    wp::float64 var_4;
    wp::float64 var_5;
    wp::float64 var_6;
    wp::vec_t<3, wp::float64> var_7;
    const wp::int32 var_8 = 1;
    bool var_9;
    wp::float64 var_10;
    wp::float64 var_11;
    wp::float64 var_12;
    wp::vec_t<3, wp::float64> var_13;
    const wp::int32 var_14 = 2;
    bool var_15;
    wp::float64 var_16;
    wp::float64 var_17;
    wp::float64 var_18;
    wp::vec_t<3, wp::float64> var_19;
    const wp::int32 var_20 = 3;
    bool var_21;
    wp::vec_t<3, wp::float64> var_22;
    const wp::int32 var_23 = 4;
    bool var_24;
    wp::vec_t<3, wp::float64> var_25;
    wp::vec_t<3, wp::float64> var_26;
    //---------
    // dual vars
    wp::float64 adj_0 = {};
    wp::float64 adj_1 = {};
    wp::int32 adj_2 = {};
    bool adj_3 = {};
    wp::float64 adj_4 = {};
    wp::float64 adj_5 = {};
    wp::float64 adj_6 = {};
    wp::vec_t<3, wp::float64> adj_7 = {};
    wp::int32 adj_8 = {};
    bool adj_9 = {};
    wp::float64 adj_10 = {};
    wp::float64 adj_11 = {};
    wp::float64 adj_12 = {};
    wp::vec_t<3, wp::float64> adj_13 = {};
    wp::int32 adj_14 = {};
    bool adj_15 = {};
    wp::float64 adj_16 = {};
    wp::float64 adj_17 = {};
    wp::float64 adj_18 = {};
    wp::vec_t<3, wp::float64> adj_19 = {};
    wp::int32 adj_20 = {};
    bool adj_21 = {};
    wp::vec_t<3, wp::float64> adj_22 = {};
    wp::int32 adj_23 = {};
    bool adj_24 = {};
    wp::vec_t<3, wp::float64> adj_25 = {};
    wp::vec_t<3, wp::float64> adj_26 = {};
    //---------
    // forward
    // def plane_normal(i: int, s: wp.float64) -> wp.vec3d:                                   <L 49>
    // one = wp.float64(1.0)                                                                  <L 51>
    var_0 = 1.0;
    // zero = wp.float64(0.0)                                                                 <L 52>
    var_1 = 0.0;
    // if i == 0:                                                                             <L 53>
    var_3 = (var_i == var_2);
    if (var_3) {
        // return wp.vec3d(one + s, zero, -(one - s))                                         <L 54>
        var_4 = wp::add(var_0, var_s);
        var_5 = wp::sub(var_0, var_s);
        var_6 = wp::neg(var_5);
        var_7 = wp::vec_t<3, wp::float64>(var_4, var_1, var_6);
        goto label0;
    }
    // if i == 1:                                                                             <L 55>
    var_9 = (var_i == var_8);
    if (var_9) {
        // return wp.vec3d(one + s, -(one - s), zero)                                         <L 56>
        var_10 = wp::add(var_0, var_s);
        var_11 = wp::sub(var_0, var_s);
        var_12 = wp::neg(var_11);
        var_13 = wp::vec_t<3, wp::float64>(var_10, var_12, var_1);
        goto label1;
    }
    // if i == 2:                                                                             <L 57>
    var_15 = (var_i == var_14);
    if (var_15) {
        // return wp.vec3d(zero, one + s, -(one - s))                                         <L 58>
        var_16 = wp::add(var_0, var_s);
        var_17 = wp::sub(var_0, var_s);
        var_18 = wp::neg(var_17);
        var_19 = wp::vec_t<3, wp::float64>(var_1, var_16, var_18);
        goto label2;
    }
    // if i == 3:                                                                             <L 59>
    var_21 = (var_i == var_20);
    if (var_21) {
        // return wp.vec3d(one, zero, zero)                                                   <L 60>
        var_22 = wp::vec_t<3, wp::float64>(var_0, var_1, var_1);
        goto label3;
    }
    // if i == 4:                                                                             <L 61>
    var_24 = (var_i == var_23);
    if (var_24) {
        // return wp.vec3d(zero, one, zero)                                                   <L 62>
        var_25 = wp::vec_t<3, wp::float64>(var_1, var_0, var_1);
        goto label4;
    }
    // return wp.vec3d(zero, zero, one)                                                       <L 63>
    var_26 = wp::vec_t<3, wp::float64>(var_1, var_1, var_0);
    goto label5;
    //---------
    // reverse
    label5:;
    adj_26 += adj_ret;
    wp::adj_vec_t(var_1, var_1, var_0, adj_1, adj_1, adj_0, adj_26);
    // adj: return wp.vec3d(zero, zero, one)                                                  <L 63>
    if (var_24) {
        label4:;
        adj_25 += adj_ret;
        wp::adj_vec_t(var_1, var_0, var_1, adj_1, adj_0, adj_1, adj_25);
        // adj: return wp.vec3d(zero, one, zero)                                              <L 62>
    }
    // adj: if i == 4:                                                                        <L 61>
    if (var_21) {
        label3:;
        adj_22 += adj_ret;
        wp::adj_vec_t(var_0, var_1, var_1, adj_0, adj_1, adj_1, adj_22);
        // adj: return wp.vec3d(one, zero, zero)                                              <L 60>
    }
    // adj: if i == 3:                                                                        <L 59>
    if (var_15) {
        label2:;
        adj_19 += adj_ret;
        wp::adj_vec_t(var_1, var_16, var_18, adj_1, adj_16, adj_18, adj_19);
        wp::adj_neg(var_17, adj_17, adj_18);
        wp::adj_sub(var_0, var_s, adj_0, adj_s, adj_17);
        wp::adj_add(var_0, var_s, adj_0, adj_s, adj_16);
        // adj: return wp.vec3d(zero, one + s, -(one - s))                                    <L 58>
    }
    // adj: if i == 2:                                                                        <L 57>
    if (var_9) {
        label1:;
        adj_13 += adj_ret;
        wp::adj_vec_t(var_10, var_12, var_1, adj_10, adj_12, adj_1, adj_13);
        wp::adj_neg(var_11, adj_11, adj_12);
        wp::adj_sub(var_0, var_s, adj_0, adj_s, adj_11);
        wp::adj_add(var_0, var_s, adj_0, adj_s, adj_10);
        // adj: return wp.vec3d(one + s, -(one - s), zero)                                    <L 56>
    }
    // adj: if i == 1:                                                                        <L 55>
    if (var_3) {
        label0:;
        adj_7 += adj_ret;
        wp::adj_vec_t(var_4, var_1, var_6, adj_4, adj_1, adj_6, adj_7);
        wp::adj_neg(var_5, adj_5, adj_6);
        wp::adj_sub(var_0, var_s, adj_0, adj_s, adj_5);
        wp::adj_add(var_0, var_s, adj_0, adj_s, adj_4);
        // adj: return wp.vec3d(one + s, zero, -(one - s))                                    <L 54>
    }
    // adj: if i == 0:                                                                        <L 53>
    // adj: zero = wp.float64(0.0)                                                            <L 52>
    // adj: one = wp.float64(1.0)                                                             <L 51>
    // adj: def plane_normal(i: int, s: wp.float64) -> wp.vec3d:                              <L 49>
    return;
}


// /work/main/src/matgns/mpm/return_mapping.py:66
static void adj_plane_limit_0(
    wp::int32 var_i,
    wp::float64 var_k_mc,
    wp::float64 var_t,
    wp::int32 & adj_i,
    wp::float64 & adj_k_mc,
    wp::float64 & adj_t,
    wp::float64 & adj_ret)
{
    //---------
    // primal vars
    const wp::int32 var_0 = 3;
    bool var_1;
    //---------
    // dual vars
    wp::int32 adj_0 = {};
    bool adj_1 = {};
    //---------
    // forward
    // def plane_limit(i: int, k_mc: wp.float64, t: wp.float64) -> wp.float64:                <L 67>
    // if i < 3:                                                                              <L 68>
    var_1 = (var_i < var_0);
    if (var_1) {
        // return k_mc                                                                        <L 69>
        goto label0;
    }
    // return t                                                                               <L 70>
    goto label1;
    //---------
    // reverse
    label1:;
    adj_t += adj_ret;
    // adj: return t                                                                          <L 70>
    if (var_1) {
        label0:;
        adj_k_mc += adj_ret;
        // adj: return k_mc                                                                   <L 69>
    }
    // adj: if i < 3:                                                                         <L 68>
    // adj: def plane_limit(i: int, k_mc: wp.float64, t: wp.float64) -> wp.float64:           <L 67>
    return;
}


// /work/main/src/matgns/mpm/return_mapping.py:181
static void adj_violated_planes_0(
    wp::vec_t<3, wp::float64> var_s,
    wp::float64 var_sin_phi,
    wp::float64 var_k_mc,
    wp::float64 var_t,
    wp::vec_t<3, wp::float64> & adj_s,
    wp::float64 & adj_sin_phi,
    wp::float64 & adj_k_mc,
    wp::float64 & adj_t,
    wp::int32 & adj_ret)
{
    //---------
    // primal vars
    const wp::int32 var_0 = 0;
    const wp::int32 var_1 = 0;
    wp::vec_t<3, wp::float64> var_2;
    wp::float64 var_3;
    wp::float64 var_4;
    wp::float64 var_5;
    wp::float64 var_6;
    bool var_7;
    const wp::int32 var_8 = 1;
    wp::int32 var_9;
    wp::int32 var_10;
    wp::int32 var_11;
    const wp::int32 var_12 = 1;
    wp::vec_t<3, wp::float64> var_13;
    wp::float64 var_14;
    wp::float64 var_15;
    wp::float64 var_16;
    wp::float64 var_17;
    bool var_18;
    const wp::int32 var_19 = 1;
    wp::int32 var_20;
    wp::int32 var_21;
    wp::int32 var_22;
    const wp::int32 var_23 = 2;
    wp::vec_t<3, wp::float64> var_24;
    wp::float64 var_25;
    wp::float64 var_26;
    wp::float64 var_27;
    wp::float64 var_28;
    bool var_29;
    const wp::int32 var_30 = 1;
    wp::int32 var_31;
    wp::int32 var_32;
    wp::int32 var_33;
    const wp::int32 var_34 = 3;
    wp::vec_t<3, wp::float64> var_35;
    wp::float64 var_36;
    wp::float64 var_37;
    wp::float64 var_38;
    wp::float64 var_39;
    bool var_40;
    const wp::int32 var_41 = 1;
    wp::int32 var_42;
    wp::int32 var_43;
    wp::int32 var_44;
    const wp::int32 var_45 = 4;
    wp::vec_t<3, wp::float64> var_46;
    wp::float64 var_47;
    wp::float64 var_48;
    wp::float64 var_49;
    wp::float64 var_50;
    bool var_51;
    const wp::int32 var_52 = 1;
    wp::int32 var_53;
    wp::int32 var_54;
    wp::int32 var_55;
    const wp::int32 var_56 = 5;
    wp::vec_t<3, wp::float64> var_57;
    wp::float64 var_58;
    wp::float64 var_59;
    wp::float64 var_60;
    wp::float64 var_61;
    bool var_62;
    const wp::int32 var_63 = 1;
    wp::int32 var_64;
    wp::int32 var_65;
    wp::int32 var_66;
    //---------
    // dual vars
    wp::int32 adj_0 = {};
    wp::int32 adj_1 = {};
    wp::vec_t<3, wp::float64> adj_2 = {};
    wp::float64 adj_3 = {};
    wp::float64 adj_4 = {};
    wp::float64 adj_5 = {};
    wp::float64 adj_6 = {};
    bool adj_7 = {};
    wp::int32 adj_8 = {};
    wp::int32 adj_9 = {};
    wp::int32 adj_10 = {};
    wp::int32 adj_11 = {};
    wp::int32 adj_12 = {};
    wp::vec_t<3, wp::float64> adj_13 = {};
    wp::float64 adj_14 = {};
    wp::float64 adj_15 = {};
    wp::float64 adj_16 = {};
    wp::float64 adj_17 = {};
    bool adj_18 = {};
    wp::int32 adj_19 = {};
    wp::int32 adj_20 = {};
    wp::int32 adj_21 = {};
    wp::int32 adj_22 = {};
    wp::int32 adj_23 = {};
    wp::vec_t<3, wp::float64> adj_24 = {};
    wp::float64 adj_25 = {};
    wp::float64 adj_26 = {};
    wp::float64 adj_27 = {};
    wp::float64 adj_28 = {};
    bool adj_29 = {};
    wp::int32 adj_30 = {};
    wp::int32 adj_31 = {};
    wp::int32 adj_32 = {};
    wp::int32 adj_33 = {};
    wp::int32 adj_34 = {};
    wp::vec_t<3, wp::float64> adj_35 = {};
    wp::float64 adj_36 = {};
    wp::float64 adj_37 = {};
    wp::float64 adj_38 = {};
    wp::float64 adj_39 = {};
    bool adj_40 = {};
    wp::int32 adj_41 = {};
    wp::int32 adj_42 = {};
    wp::int32 adj_43 = {};
    wp::int32 adj_44 = {};
    wp::int32 adj_45 = {};
    wp::vec_t<3, wp::float64> adj_46 = {};
    wp::float64 adj_47 = {};
    wp::float64 adj_48 = {};
    wp::float64 adj_49 = {};
    wp::float64 adj_50 = {};
    bool adj_51 = {};
    wp::int32 adj_52 = {};
    wp::int32 adj_53 = {};
    wp::int32 adj_54 = {};
    wp::int32 adj_55 = {};
    wp::int32 adj_56 = {};
    wp::vec_t<3, wp::float64> adj_57 = {};
    wp::float64 adj_58 = {};
    wp::float64 adj_59 = {};
    wp::float64 adj_60 = {};
    wp::float64 adj_61 = {};
    bool adj_62 = {};
    wp::int32 adj_63 = {};
    wp::int32 adj_64 = {};
    wp::int32 adj_65 = {};
    wp::int32 adj_66 = {};
    //---------
    // forward
    // def violated_planes(s: wp.vec3d, sin_phi: wp.float64, k_mc: wp.float64, t: wp.float64) -> int:       <L 182>
    // mask = 0                                                                               <L 184>
    // for i in range(6):                                                                     <L 185>
    // if wp.dot(plane_normal(i, sin_phi), s) - plane_limit(i, k_mc, t) > wp.float64(0.0):       <L 186>
    var_2 = plane_normal_0(var_1, var_sin_phi);
    var_3 = wp::dot(var_2, var_s);
    var_4 = plane_limit_0(var_1, var_k_mc, var_t);
    var_5 = wp::sub(var_3, var_4);
    var_6 = 0.0;
    var_7 = (var_5 > var_6);
    if (var_7) {
        // mask = mask | (1 << i)                                                             <L 187>
        var_9 = wp::lshift(var_8, var_1);
        var_10 = wp::bit_or(var_0, var_9);
    }
    var_11 = wp::where(var_7, var_10, var_0);
    // if wp.dot(plane_normal(i, sin_phi), s) - plane_limit(i, k_mc, t) > wp.float64(0.0):       <L 186>
    var_13 = plane_normal_0(var_12, var_sin_phi);
    var_14 = wp::dot(var_13, var_s);
    var_15 = plane_limit_0(var_12, var_k_mc, var_t);
    var_16 = wp::sub(var_14, var_15);
    var_17 = 0.0;
    var_18 = (var_16 > var_17);
    if (var_18) {
        // mask = mask | (1 << i)                                                             <L 187>
        var_20 = wp::lshift(var_19, var_12);
        var_21 = wp::bit_or(var_11, var_20);
    }
    var_22 = wp::where(var_18, var_21, var_11);
    // if wp.dot(plane_normal(i, sin_phi), s) - plane_limit(i, k_mc, t) > wp.float64(0.0):       <L 186>
    var_24 = plane_normal_0(var_23, var_sin_phi);
    var_25 = wp::dot(var_24, var_s);
    var_26 = plane_limit_0(var_23, var_k_mc, var_t);
    var_27 = wp::sub(var_25, var_26);
    var_28 = 0.0;
    var_29 = (var_27 > var_28);
    if (var_29) {
        // mask = mask | (1 << i)                                                             <L 187>
        var_31 = wp::lshift(var_30, var_23);
        var_32 = wp::bit_or(var_22, var_31);
    }
    var_33 = wp::where(var_29, var_32, var_22);
    // if wp.dot(plane_normal(i, sin_phi), s) - plane_limit(i, k_mc, t) > wp.float64(0.0):       <L 186>
    var_35 = plane_normal_0(var_34, var_sin_phi);
    var_36 = wp::dot(var_35, var_s);
    var_37 = plane_limit_0(var_34, var_k_mc, var_t);
    var_38 = wp::sub(var_36, var_37);
    var_39 = 0.0;
    var_40 = (var_38 > var_39);
    if (var_40) {
        // mask = mask | (1 << i)                                                             <L 187>
        var_42 = wp::lshift(var_41, var_34);
        var_43 = wp::bit_or(var_33, var_42);
    }
    var_44 = wp::where(var_40, var_43, var_33);
    // if wp.dot(plane_normal(i, sin_phi), s) - plane_limit(i, k_mc, t) > wp.float64(0.0):       <L 186>
    var_46 = plane_normal_0(var_45, var_sin_phi);
    var_47 = wp::dot(var_46, var_s);
    var_48 = plane_limit_0(var_45, var_k_mc, var_t);
    var_49 = wp::sub(var_47, var_48);
    var_50 = 0.0;
    var_51 = (var_49 > var_50);
    if (var_51) {
        // mask = mask | (1 << i)                                                             <L 187>
        var_53 = wp::lshift(var_52, var_45);
        var_54 = wp::bit_or(var_44, var_53);
    }
    var_55 = wp::where(var_51, var_54, var_44);
    // if wp.dot(plane_normal(i, sin_phi), s) - plane_limit(i, k_mc, t) > wp.float64(0.0):       <L 186>
    var_57 = plane_normal_0(var_56, var_sin_phi);
    var_58 = wp::dot(var_57, var_s);
    var_59 = plane_limit_0(var_56, var_k_mc, var_t);
    var_60 = wp::sub(var_58, var_59);
    var_61 = 0.0;
    var_62 = (var_60 > var_61);
    if (var_62) {
        // mask = mask | (1 << i)                                                             <L 187>
        var_64 = wp::lshift(var_63, var_56);
        var_65 = wp::bit_or(var_55, var_64);
    }
    var_66 = wp::where(var_62, var_65, var_55);
    // return mask                                                                            <L 188>
    goto label0;
    //---------
    // reverse
    label0:;
    adj_66 += adj_ret;
    // adj: return mask                                                                       <L 188>
    wp::adj_where(var_62, var_65, var_55, adj_62, adj_65, adj_55, adj_66);
    if (var_62) {
        // adj: mask = mask | (1 << i)                                                        <L 187>
    }
    wp::adj_sub(var_58, var_59, adj_58, adj_59, adj_60);
    adj_plane_limit_0(var_56, var_k_mc, var_t, adj_56, adj_k_mc, adj_t, adj_59);
    wp::adj_dot(var_57, var_s, adj_57, adj_s, adj_58);
    adj_plane_normal_0(var_56, var_sin_phi, adj_56, adj_sin_phi, adj_57);
    // adj: if wp.dot(plane_normal(i, sin_phi), s) - plane_limit(i, k_mc, t) > wp.float64(0.0):  <L 186>
    wp::adj_where(var_51, var_54, var_44, adj_51, adj_54, adj_44, adj_55);
    if (var_51) {
        // adj: mask = mask | (1 << i)                                                        <L 187>
    }
    wp::adj_sub(var_47, var_48, adj_47, adj_48, adj_49);
    adj_plane_limit_0(var_45, var_k_mc, var_t, adj_45, adj_k_mc, adj_t, adj_48);
    wp::adj_dot(var_46, var_s, adj_46, adj_s, adj_47);
    adj_plane_normal_0(var_45, var_sin_phi, adj_45, adj_sin_phi, adj_46);
    // adj: if wp.dot(plane_normal(i, sin_phi), s) - plane_limit(i, k_mc, t) > wp.float64(0.0):  <L 186>
    wp::adj_where(var_40, var_43, var_33, adj_40, adj_43, adj_33, adj_44);
    if (var_40) {
        // adj: mask = mask | (1 << i)                                                        <L 187>
    }
    wp::adj_sub(var_36, var_37, adj_36, adj_37, adj_38);
    adj_plane_limit_0(var_34, var_k_mc, var_t, adj_34, adj_k_mc, adj_t, adj_37);
    wp::adj_dot(var_35, var_s, adj_35, adj_s, adj_36);
    adj_plane_normal_0(var_34, var_sin_phi, adj_34, adj_sin_phi, adj_35);
    // adj: if wp.dot(plane_normal(i, sin_phi), s) - plane_limit(i, k_mc, t) > wp.float64(0.0):  <L 186>
    wp::adj_where(var_29, var_32, var_22, adj_29, adj_32, adj_22, adj_33);
    if (var_29) {
        // adj: mask = mask | (1 << i)                                                        <L 187>
    }
    wp::adj_sub(var_25, var_26, adj_25, adj_26, adj_27);
    adj_plane_limit_0(var_23, var_k_mc, var_t, adj_23, adj_k_mc, adj_t, adj_26);
    wp::adj_dot(var_24, var_s, adj_24, adj_s, adj_25);
    adj_plane_normal_0(var_23, var_sin_phi, adj_23, adj_sin_phi, adj_24);
    // adj: if wp.dot(plane_normal(i, sin_phi), s) - plane_limit(i, k_mc, t) > wp.float64(0.0):  <L 186>
    wp::adj_where(var_18, var_21, var_11, adj_18, adj_21, adj_11, adj_22);
    if (var_18) {
        // adj: mask = mask | (1 << i)                                                        <L 187>
    }
    wp::adj_sub(var_14, var_15, adj_14, adj_15, adj_16);
    adj_plane_limit_0(var_12, var_k_mc, var_t, adj_12, adj_k_mc, adj_t, adj_15);
    wp::adj_dot(var_13, var_s, adj_13, adj_s, adj_14);
    adj_plane_normal_0(var_12, var_sin_phi, adj_12, adj_sin_phi, adj_13);
    // adj: if wp.dot(plane_normal(i, sin_phi), s) - plane_limit(i, k_mc, t) > wp.float64(0.0):  <L 186>
    wp::adj_where(var_7, var_10, var_0, adj_7, adj_10, adj_0, adj_11);
    if (var_7) {
        // adj: mask = mask | (1 << i)                                                        <L 187>
    }
    wp::adj_sub(var_3, var_4, adj_3, adj_4, adj_5);
    adj_plane_limit_0(var_1, var_k_mc, var_t, adj_1, adj_k_mc, adj_t, adj_4);
    wp::adj_dot(var_2, var_s, adj_2, adj_s, adj_3);
    adj_plane_normal_0(var_1, var_sin_phi, adj_1, adj_sin_phi, adj_2);
    // adj: if wp.dot(plane_normal(i, sin_phi), s) - plane_limit(i, k_mc, t) > wp.float64(0.0):  <L 186>
    // adj: for i in range(6):                                                                <L 185>
    // adj: mask = 0                                                                          <L 184>
    // adj: def violated_planes(s: wp.vec3d, sin_phi: wp.float64, k_mc: wp.float64, t: wp.float64) -> int:  <L 182>
    return;
}


// /work/main/src/matgns/mpm/return_mapping.py:73
static void adj_elastic_direction_0(
    wp::vec_t<3, wp::float64> var_g,
    wp::float64 var_lam_over_2g,
    wp::vec_t<3, wp::float64> & adj_g,
    wp::float64 & adj_lam_over_2g,
    wp::vec_t<3, wp::float64> & adj_ret)
{
    //---------
    // primal vars
    const wp::int32 var_0 = 0;
    wp::float64 var_1;
    const wp::int32 var_2 = 1;
    wp::float64 var_3;
    wp::float64 var_4;
    const wp::int32 var_5 = 2;
    wp::float64 var_6;
    wp::float64 var_7;
    wp::float64 var_8;
    wp::vec_t<3, wp::float64> var_9;
    wp::vec_t<3, wp::float64> var_10;
    //---------
    // dual vars
    wp::int32 adj_0 = {};
    wp::float64 adj_1 = {};
    wp::int32 adj_2 = {};
    wp::float64 adj_3 = {};
    wp::float64 adj_4 = {};
    wp::int32 adj_5 = {};
    wp::float64 adj_6 = {};
    wp::float64 adj_7 = {};
    wp::float64 adj_8 = {};
    wp::vec_t<3, wp::float64> adj_9 = {};
    wp::vec_t<3, wp::float64> adj_10 = {};
    //---------
    // forward
    // def elastic_direction(g: wp.vec3d, lam_over_2g: wp.float64) -> wp.vec3d:               <L 74>
    // tr = lam_over_2g * (g[0] + g[1] + g[2])                                                <L 76>
    var_1 = wp::extract(var_g, var_0);
    var_3 = wp::extract(var_g, var_2);
    var_4 = wp::add(var_1, var_3);
    var_6 = wp::extract(var_g, var_5);
    var_7 = wp::add(var_4, var_6);
    var_8 = wp::mul(var_lam_over_2g, var_7);
    // return g + wp.vec3d(tr, tr, tr)                                                        <L 77>
    var_9 = wp::vec_t<3, wp::float64>(var_8, var_8, var_8);
    var_10 = wp::add(var_g, var_9);
    goto label0;
    //---------
    // reverse
    label0:;
    adj_10 += adj_ret;
    wp::adj_add(var_g, var_9, adj_g, adj_9, adj_10);
    wp::adj_vec_t(var_8, var_8, var_8, adj_8, adj_8, adj_8, adj_9);
    // adj: return g + wp.vec3d(tr, tr, tr)                                                   <L 77>
    wp::adj_mul(var_lam_over_2g, var_7, adj_lam_over_2g, adj_7, adj_8);
    wp::adj_add(var_4, var_6, adj_4, adj_6, adj_7);
    wp::adj_extract(var_g, var_5, adj_g, adj_5, adj_6);
    wp::adj_add(var_1, var_3, adj_1, adj_3, adj_4);
    wp::adj_extract(var_g, var_2, adj_g, adj_2, adj_3);
    wp::adj_extract(var_g, var_0, adj_g, adj_0, adj_1);
    // adj: tr = lam_over_2g * (g[0] + g[1] + g[2])                                           <L 76>
    // adj: def elastic_direction(g: wp.vec3d, lam_over_2g: wp.float64) -> wp.vec3d:          <L 74>
    return;
}


// /work/main/src/matgns/mpm/return_mapping.py:109
static void adj_try_active_set_0(
    wp::vec_t<3, wp::float64> var_s_tr,
    wp::int32 var_a,
    wp::int32 var_b,
    wp::int32 var_c,
    wp::int32 var_k,
    wp::float64 var_sin_phi,
    wp::float64 var_sin_psi,
    wp::float64 var_k_mc,
    wp::float64 var_t,
    wp::float64 var_lam_over_2g,
    wp::float64 var_scale,
    wp::vec_t<3, wp::float64> & adj_s_tr,
    wp::int32 & adj_a,
    wp::int32 & adj_b,
    wp::int32 & adj_c,
    wp::int32 & adj_k,
    wp::float64 & adj_sin_phi,
    wp::float64 & adj_sin_psi,
    wp::float64 & adj_k_mc,
    wp::float64 & adj_t,
    wp::float64 & adj_lam_over_2g,
    wp::float64 & adj_scale,
    ReturnResult_9c597d10 & adj_ret)
{
    //---------
    // primal vars
    wp::float64 var_0;
    wp::float64 var_1;
    ReturnResult_9c597d10 var_2;
    wp::vec_t<3, wp::float64> var_3;
    const wp::int32 var_4 = -1;
    wp::vec_t<3, wp::float64> var_5;
    wp::vec_t<3, wp::float64> var_6;
    wp::vec_t<3, wp::float64> var_7;
    wp::vec_t<3, wp::float64> var_8;
    wp::vec_t<3, wp::float64> var_9;
    wp::vec_t<3, wp::float64> var_10;
    wp::vec_t<3, wp::float64> var_11;
    wp::vec_t<3, wp::float64> var_12;
    wp::vec_t<3, wp::float64> var_13;
    wp::float64 var_14;
    wp::float64 var_15;
    wp::float64 var_16;
    wp::float64 var_17;
    wp::float64 var_18;
    wp::float64 var_19;
    wp::float64 var_20;
    wp::float64 var_21;
    wp::float64 var_22;
    wp::float64 var_23;
    wp::float64 var_24;
    wp::float64 var_25;
    wp::vec_t<3, wp::float64> var_26;
    const wp::int32 var_27 = 1;
    bool var_28;
    wp::float64 var_29;
    bool var_30;
    wp::float64 var_31;
    wp::vec_t<3, wp::float64> var_32;
    const wp::int32 var_33 = 2;
    bool var_34;
    wp::float64 var_35;
    wp::float64 var_36;
    wp::float64 var_37;
    wp::float64 var_38;
    wp::float64 var_39;
    wp::float64 var_40;
    wp::float64 var_41;
    wp::float64 var_42;
    bool var_43;
    wp::float64 var_44;
    wp::float64 var_45;
    wp::float64 var_46;
    wp::float64 var_47;
    wp::float64 var_48;
    wp::float64 var_49;
    wp::float64 var_50;
    wp::float64 var_51;
    wp::vec_t<3, wp::float64> var_52;
    wp::float64 var_53;
    wp::float64 var_54;
    wp::float64 var_55;
    wp::float64 var_56;
    wp::float64 var_57;
    wp::float64 var_58;
    wp::float64 var_59;
    wp::float64 var_60;
    wp::float64 var_61;
    wp::mat_t<3, 3, wp::float64> var_62;
    wp::float64 var_63;
    wp::float64 var_64;
    bool var_65;
    wp::mat_t<3, 3, wp::float64> var_66;
    wp::vec_t<3, wp::float64> var_67;
    wp::vec_t<3, wp::float64> var_68;
    wp::vec_t<3, wp::float64> var_69;
    wp::vec_t<3, wp::float64> var_70;
    wp::float64 var_71;
    const wp::float32 var_72 = 1e-06;
    wp::float64 var_73;
    bool var_74;
    const wp::int32 var_75 = 0;
    wp::float64 var_76;
    bool var_77;
    const wp::int32 var_78 = 1;
    wp::float64 var_79;
    bool var_80;
    const wp::int32 var_81 = 2;
    wp::float64 var_82;
    bool var_83;
    const wp::int32 var_84 = 0;
    wp::float64 var_85;
    wp::vec_t<3, wp::float64> var_86;
    const wp::int32 var_87 = 1;
    wp::float64 var_88;
    wp::vec_t<3, wp::float64> var_89;
    wp::vec_t<3, wp::float64> var_90;
    const wp::int32 var_91 = 2;
    wp::float64 var_92;
    wp::vec_t<3, wp::float64> var_93;
    wp::vec_t<3, wp::float64> var_94;
    wp::vec_t<3, wp::float64> var_95;
    wp::vec_t<3, wp::float64> var_96;
    wp::float64 var_97;
    wp::float64 var_98;
    wp::float64 var_99;
    bool var_100;
    const wp::int32 var_101 = 1;
    wp::int32 var_102;
    const wp::int32 var_103 = 1;
    bool var_104;
    const wp::int32 var_105 = 1;
    wp::int32 var_106;
    wp::int32 var_107;
    wp::int32 var_108;
    const wp::int32 var_109 = 2;
    bool var_110;
    const wp::int32 var_111 = 1;
    wp::int32 var_112;
    wp::int32 var_113;
    wp::int32 var_114;
    wp::vec_t<3, wp::float64> var_115;
    //---------
    // dual vars
    wp::float64 adj_0 = {};
    wp::float64 adj_1 = {};
    ReturnResult_9c597d10 adj_2 = {};
    wp::vec_t<3, wp::float64> adj_3 = {};
    wp::int32 adj_4 = {};
    wp::vec_t<3, wp::float64> adj_5 = {};
    wp::vec_t<3, wp::float64> adj_6 = {};
    wp::vec_t<3, wp::float64> adj_7 = {};
    wp::vec_t<3, wp::float64> adj_8 = {};
    wp::vec_t<3, wp::float64> adj_9 = {};
    wp::vec_t<3, wp::float64> adj_10 = {};
    wp::vec_t<3, wp::float64> adj_11 = {};
    wp::vec_t<3, wp::float64> adj_12 = {};
    wp::vec_t<3, wp::float64> adj_13 = {};
    wp::float64 adj_14 = {};
    wp::float64 adj_15 = {};
    wp::float64 adj_16 = {};
    wp::float64 adj_17 = {};
    wp::float64 adj_18 = {};
    wp::float64 adj_19 = {};
    wp::float64 adj_20 = {};
    wp::float64 adj_21 = {};
    wp::float64 adj_22 = {};
    wp::float64 adj_23 = {};
    wp::float64 adj_24 = {};
    wp::float64 adj_25 = {};
    wp::vec_t<3, wp::float64> adj_26 = {};
    wp::int32 adj_27 = {};
    bool adj_28 = {};
    wp::float64 adj_29 = {};
    bool adj_30 = {};
    wp::float64 adj_31 = {};
    wp::vec_t<3, wp::float64> adj_32 = {};
    wp::int32 adj_33 = {};
    bool adj_34 = {};
    wp::float64 adj_35 = {};
    wp::float64 adj_36 = {};
    wp::float64 adj_37 = {};
    wp::float64 adj_38 = {};
    wp::float64 adj_39 = {};
    wp::float64 adj_40 = {};
    wp::float64 adj_41 = {};
    wp::float64 adj_42 = {};
    bool adj_43 = {};
    wp::float64 adj_44 = {};
    wp::float64 adj_45 = {};
    wp::float64 adj_46 = {};
    wp::float64 adj_47 = {};
    wp::float64 adj_48 = {};
    wp::float64 adj_49 = {};
    wp::float64 adj_50 = {};
    wp::float64 adj_51 = {};
    wp::vec_t<3, wp::float64> adj_52 = {};
    wp::float64 adj_53 = {};
    wp::float64 adj_54 = {};
    wp::float64 adj_55 = {};
    wp::float64 adj_56 = {};
    wp::float64 adj_57 = {};
    wp::float64 adj_58 = {};
    wp::float64 adj_59 = {};
    wp::float64 adj_60 = {};
    wp::float64 adj_61 = {};
    wp::mat_t<3, 3, wp::float64> adj_62 = {};
    wp::float64 adj_63 = {};
    wp::float64 adj_64 = {};
    bool adj_65 = {};
    wp::mat_t<3, 3, wp::float64> adj_66 = {};
    wp::vec_t<3, wp::float64> adj_67 = {};
    wp::vec_t<3, wp::float64> adj_68 = {};
    wp::vec_t<3, wp::float64> adj_69 = {};
    wp::vec_t<3, wp::float64> adj_70 = {};
    wp::float64 adj_71 = {};
    wp::float32 adj_72 = {};
    wp::float64 adj_73 = {};
    bool adj_74 = {};
    wp::int32 adj_75 = {};
    wp::float64 adj_76 = {};
    bool adj_77 = {};
    wp::int32 adj_78 = {};
    wp::float64 adj_79 = {};
    bool adj_80 = {};
    wp::int32 adj_81 = {};
    wp::float64 adj_82 = {};
    bool adj_83 = {};
    wp::int32 adj_84 = {};
    wp::float64 adj_85 = {};
    wp::vec_t<3, wp::float64> adj_86 = {};
    wp::int32 adj_87 = {};
    wp::float64 adj_88 = {};
    wp::vec_t<3, wp::float64> adj_89 = {};
    wp::vec_t<3, wp::float64> adj_90 = {};
    wp::int32 adj_91 = {};
    wp::float64 adj_92 = {};
    wp::vec_t<3, wp::float64> adj_93 = {};
    wp::vec_t<3, wp::float64> adj_94 = {};
    wp::vec_t<3, wp::float64> adj_95 = {};
    wp::vec_t<3, wp::float64> adj_96 = {};
    wp::float64 adj_97 = {};
    wp::float64 adj_98 = {};
    wp::float64 adj_99 = {};
    bool adj_100 = {};
    wp::int32 adj_101 = {};
    wp::int32 adj_102 = {};
    wp::int32 adj_103 = {};
    bool adj_104 = {};
    wp::int32 adj_105 = {};
    wp::int32 adj_106 = {};
    wp::int32 adj_107 = {};
    wp::int32 adj_108 = {};
    wp::int32 adj_109 = {};
    bool adj_110 = {};
    wp::int32 adj_111 = {};
    wp::int32 adj_112 = {};
    wp::int32 adj_113 = {};
    wp::int32 adj_114 = {};
    wp::vec_t<3, wp::float64> adj_115 = {};
    //---------
    // forward
    // def try_active_set(                                                                    <L 110>
    // zero = wp.float64(0.0)                                                                 <L 124>
    var_0 = 0.0;
    // tiny = wp.float64(1.0e-12)                                                             <L 125>
    var_1 = 1e-12;
    // res = ReturnResult()                                                                   <L 126>
    var_2 = ReturnResult_9c597d10();
    // res.stress = s_tr                                                                      <L 127>
    var_2.stress = var_s_tr;
    // res.dlam = wp.vec3d(zero, zero, zero)                                                  <L 128>
    var_3 = wp::vec_t<3, wp::float64>(var_0, var_0, var_0);
    var_2.dlam = var_3;
    // res.active = FALLBACK                                                                  <L 129>
    var_2.active = var_4;
    // n_a = plane_normal(a, sin_phi)                                                         <L 130>
    var_5 = plane_normal_0(var_a, var_sin_phi);
    // n_b = plane_normal(b, sin_phi)                                                         <L 131>
    var_6 = plane_normal_0(var_b, var_sin_phi);
    // n_c = plane_normal(c, sin_phi)                                                         <L 132>
    var_7 = plane_normal_0(var_c, var_sin_phi);
    // e_a = elastic_direction(plane_normal(a, sin_psi), lam_over_2g)                         <L 134>
    var_8 = plane_normal_0(var_a, var_sin_psi);
    var_9 = elastic_direction_0(var_8, var_lam_over_2g);
    // e_b = elastic_direction(plane_normal(b, sin_psi), lam_over_2g)                         <L 135>
    var_10 = plane_normal_0(var_b, var_sin_psi);
    var_11 = elastic_direction_0(var_10, var_lam_over_2g);
    // e_c = elastic_direction(plane_normal(c, sin_psi), lam_over_2g)                         <L 136>
    var_12 = plane_normal_0(var_c, var_sin_psi);
    var_13 = elastic_direction_0(var_12, var_lam_over_2g);
    // r_a = (wp.dot(n_a, s_tr) - plane_limit(a, k_mc, t)) / scale                            <L 137>
    var_14 = wp::dot(var_5, var_s_tr);
    var_15 = plane_limit_0(var_a, var_k_mc, var_t);
    var_16 = wp::sub(var_14, var_15);
    var_17 = wp::div(var_16, var_scale);
    // r_b = (wp.dot(n_b, s_tr) - plane_limit(b, k_mc, t)) / scale                            <L 138>
    var_18 = wp::dot(var_6, var_s_tr);
    var_19 = plane_limit_0(var_b, var_k_mc, var_t);
    var_20 = wp::sub(var_18, var_19);
    var_21 = wp::div(var_20, var_scale);
    // r_c = (wp.dot(n_c, s_tr) - plane_limit(c, k_mc, t)) / scale                            <L 139>
    var_22 = wp::dot(var_7, var_s_tr);
    var_23 = plane_limit_0(var_c, var_k_mc, var_t);
    var_24 = wp::sub(var_22, var_23);
    var_25 = wp::div(var_24, var_scale);
    // dl = wp.vec3d(zero, zero, zero)                                                        <L 140>
    var_26 = wp::vec_t<3, wp::float64>(var_0, var_0, var_0);
    // if k == 1:                                                                             <L 141>
    var_28 = (var_k == var_27);
    if (var_28) {
        // m11 = wp.dot(n_a, e_a)                                                             <L 142>
        var_29 = wp::dot(var_5, var_9);
        // if m11 < tiny:                                                                     <L 143>
        var_30 = (var_29 < var_1);
        if (var_30) {
            // return res                                                                     <L 144>
            goto label0;
        }
        // dl = wp.vec3d(r_a / m11, zero, zero)                                               <L 145>
        var_31 = wp::div(var_17, var_29);
        var_32 = wp::vec_t<3, wp::float64>(var_31, var_0, var_0);
    }
    if (!var_28) {
        // elif k == 2:                                                                       <L 146>
        var_34 = (var_k == var_33);
        if (var_34) {
            // m11 = wp.dot(n_a, e_a)                                                         <L 147>
            var_35 = wp::dot(var_5, var_9);
            // m12 = wp.dot(n_a, e_b)                                                         <L 148>
            var_36 = wp::dot(var_5, var_11);
            // m21 = wp.dot(n_b, e_a)                                                         <L 149>
            var_37 = wp::dot(var_6, var_9);
            // m22 = wp.dot(n_b, e_b)                                                         <L 150>
            var_38 = wp::dot(var_6, var_11);
            // det2 = m11 * m22 - m12 * m21                                                   <L 151>
            var_39 = wp::mul(var_35, var_38);
            var_40 = wp::mul(var_36, var_37);
            var_41 = wp::sub(var_39, var_40);
            // if wp.abs(det2) < tiny:                                                        <L 152>
            var_42 = wp::abs(var_41);
            var_43 = (var_42 < var_1);
            if (var_43) {
                // return res                                                                 <L 153>
                goto label1;
            }
            // dl = wp.vec3d((m22 * r_a - m12 * r_b) / det2, (m11 * r_b - m21 * r_a) / det2, zero)       <L 154>
            var_44 = wp::mul(var_38, var_17);
            var_45 = wp::mul(var_36, var_21);
            var_46 = wp::sub(var_44, var_45);
            var_47 = wp::div(var_46, var_41);
            var_48 = wp::mul(var_35, var_21);
            var_49 = wp::mul(var_37, var_17);
            var_50 = wp::sub(var_48, var_49);
            var_51 = wp::div(var_50, var_41);
            var_52 = wp::vec_t<3, wp::float64>(var_47, var_51, var_0);
        }
        if (!var_34) {
            // m = wp.mat33d(                                                                 <L 156>
            // wp.dot(n_a, e_a), wp.dot(n_a, e_b), wp.dot(n_a, e_c),                          <L 157>
            var_53 = wp::dot(var_5, var_9);
            var_54 = wp::dot(var_5, var_11);
            var_55 = wp::dot(var_5, var_13);
            // wp.dot(n_b, e_a), wp.dot(n_b, e_b), wp.dot(n_b, e_c),                          <L 158>
            var_56 = wp::dot(var_6, var_9);
            var_57 = wp::dot(var_6, var_11);
            var_58 = wp::dot(var_6, var_13);
            // wp.dot(n_c, e_a), wp.dot(n_c, e_b), wp.dot(n_c, e_c),                          <L 159>
            var_59 = wp::dot(var_7, var_9);
            var_60 = wp::dot(var_7, var_11);
            var_61 = wp::dot(var_7, var_13);
            var_62 = wp::mat_t<3, 3, wp::float64>(var_53, var_54, var_55, var_56, var_57, var_58, var_59, var_60, var_61);
            // if wp.abs(wp.determinant(m)) < tiny:                                           <L 161>
            var_63 = wp::determinant(var_62);
            var_64 = wp::abs(var_63);
            var_65 = (var_64 < var_1);
            if (var_65) {
                // return res                                                                 <L 162>
                goto label2;
            }
            // dl = wp.inverse(m) * wp.vec3d(r_a, r_b, r_c)                                   <L 163>
            var_66 = wp::inverse(var_62);
            var_67 = wp::vec_t<3, wp::float64>(var_17, var_21, var_25);
            var_68 = wp::mul(var_66, var_67);
        }
        var_69 = wp::where(var_34, var_52, var_68);
    }
    var_70 = wp::where(var_28, var_32, var_69);
    var_71 = wp::where(var_28, var_29, var_35);
    // neg = wp.float64(-MULTIPLIER_TOL)                                                      <L 164>
    var_73 = -1e-06;
    // if dl[0] < neg or dl[1] < neg or dl[2] < neg:                                          <L 165>
    var_76 = wp::extract(var_70, var_75);
    var_77 = (var_76 < var_73);
    var_74 = var_77;
    if (!var_74) {
        var_79 = wp::extract(var_70, var_78);
        var_80 = (var_79 < var_73);
        var_74 = var_74 || var_80;
    }
    if (!var_74) {
        var_82 = wp::extract(var_70, var_81);
        var_83 = (var_82 < var_73);
        var_74 = var_74 || var_83;
    }
    if (var_74) {
        // return res                                                                         <L 166>
        goto label3;
    }
    // s_new = s_tr - scale * (dl[0] * e_a + dl[1] * e_b + dl[2] * e_c)                       <L 167>
    var_85 = wp::extract(var_70, var_84);
    var_86 = wp::mul(var_85, var_9);
    var_88 = wp::extract(var_70, var_87);
    var_89 = wp::mul(var_88, var_11);
    var_90 = wp::add(var_86, var_89);
    var_92 = wp::extract(var_70, var_91);
    var_93 = wp::mul(var_92, var_13);
    var_94 = wp::add(var_90, var_93);
    var_95 = wp::mul(var_scale, var_94);
    var_96 = wp::sub(var_s_tr, var_95);
    // if yield_value(s_new, sin_phi, k_mc, t) > wp.float64(YIELD_TOL) * scale:               <L 168>
    var_97 = yield_value_0(var_96, var_sin_phi, var_k_mc, var_t);
    var_98 = 1e-05;
    var_99 = wp::mul(var_98, var_scale);
    var_100 = (var_97 > var_99);
    if (var_100) {
        // return res                                                                         <L 169>
        goto label4;
    }
    // mask = 1 << a                                                                          <L 170>
    var_102 = wp::lshift(var_101, var_a);
    // if k > 1:                                                                              <L 171>
    var_104 = (var_k > var_103);
    if (var_104) {
        // mask = mask | (1 << b)                                                             <L 172>
        var_106 = wp::lshift(var_105, var_b);
        var_107 = wp::bit_or(var_102, var_106);
    }
    var_108 = wp::where(var_104, var_107, var_102);
    // if k > 2:                                                                              <L 173>
    var_110 = (var_k > var_109);
    if (var_110) {
        // mask = mask | (1 << c)                                                             <L 174>
        var_112 = wp::lshift(var_111, var_c);
        var_113 = wp::bit_or(var_108, var_112);
    }
    var_114 = wp::where(var_110, var_113, var_108);
    // res.stress = s_new                                                                     <L 175>
    var_2.stress = var_96;
    // res.dlam = dl * scale                                                                  <L 176>
    var_115 = wp::mul(var_70, var_scale);
    var_2.dlam = var_115;
    // res.active = mask                                                                      <L 177>
    var_2.active = var_114;
    // return res                                                                             <L 178>
    goto label5;
    //---------
    // reverse
    label5:;
    adj_2 += adj_ret;
    // adj: return res                                                                        <L 178>
    adj_2.active = {};
    // adj: res.active = mask                                                                 <L 177>
    adj_115 += adj_2.dlam;
    adj_2.dlam = {};
    wp::adj_mul(var_70, var_scale, adj_70, adj_scale, adj_115);
    // adj: res.dlam = dl * scale                                                             <L 176>
    adj_96 += adj_2.stress;
    adj_2.stress = {};
    // adj: res.stress = s_new                                                                <L 175>
    wp::adj_where(var_110, var_113, var_108, adj_110, adj_113, adj_108, adj_114);
    if (var_110) {
        // adj: mask = mask | (1 << c)                                                        <L 174>
    }
    // adj: if k > 2:                                                                         <L 173>
    wp::adj_where(var_104, var_107, var_102, adj_104, adj_107, adj_102, adj_108);
    if (var_104) {
        // adj: mask = mask | (1 << b)                                                        <L 172>
    }
    // adj: if k > 1:                                                                         <L 171>
    // adj: mask = 1 << a                                                                     <L 170>
    if (var_100) {
        label4:;
        adj_2 += adj_ret;
        // adj: return res                                                                    <L 169>
    }
    wp::adj_mul(var_98, var_scale, adj_98, adj_scale, adj_99);
    adj_yield_value_0(var_96, var_sin_phi, var_k_mc, var_t, adj_96, adj_sin_phi, adj_k_mc, adj_t, adj_97);
    // adj: if yield_value(s_new, sin_phi, k_mc, t) > wp.float64(YIELD_TOL) * scale:          <L 168>
    wp::adj_sub(var_s_tr, var_95, adj_s_tr, adj_95, adj_96);
    wp::adj_mul(var_scale, var_94, adj_scale, adj_94, adj_95);
    wp::adj_add(var_90, var_93, adj_90, adj_93, adj_94);
    wp::adj_mul(var_92, var_13, adj_92, adj_13, adj_93);
    wp::adj_extract(var_70, var_91, adj_70, adj_91, adj_92);
    wp::adj_add(var_86, var_89, adj_86, adj_89, adj_90);
    wp::adj_mul(var_88, var_11, adj_88, adj_11, adj_89);
    wp::adj_extract(var_70, var_87, adj_70, adj_87, adj_88);
    wp::adj_mul(var_85, var_9, adj_85, adj_9, adj_86);
    wp::adj_extract(var_70, var_84, adj_70, adj_84, adj_85);
    // adj: s_new = s_tr - scale * (dl[0] * e_a + dl[1] * e_b + dl[2] * e_c)                  <L 167>
    if (var_74) {
        label3:;
        adj_2 += adj_ret;
        // adj: return res                                                                    <L 166>
    }
    if (!var_74) {
        wp::adj_extract(var_70, var_81, adj_70, adj_81, adj_82);
    }
    if (!var_74) {
        wp::adj_extract(var_70, var_78, adj_70, adj_78, adj_79);
    }
    wp::adj_extract(var_70, var_75, adj_70, adj_75, adj_76);
    // adj: if dl[0] < neg or dl[1] < neg or dl[2] < neg:                                     <L 165>
    // adj: neg = wp.float64(-MULTIPLIER_TOL)                                                 <L 164>
    wp::adj_where(var_28, var_29, var_35, adj_28, adj_29, adj_35, adj_71);
    wp::adj_where(var_28, var_32, var_69, adj_28, adj_32, adj_69, adj_70);
    if (!var_28) {
        wp::adj_where(var_34, var_52, var_68, adj_34, adj_52, adj_68, adj_69);
        if (!var_34) {
            wp::adj_mul(var_66, var_67, adj_66, adj_67, adj_68);
            wp::adj_vec_t(var_17, var_21, var_25, adj_17, adj_21, adj_25, adj_67);
            wp::adj_inverse(var_62, var_66, adj_62, adj_66);
            // adj: dl = wp.inverse(m) * wp.vec3d(r_a, r_b, r_c)                              <L 163>
            if (var_65) {
                label2:;
                adj_2 += adj_ret;
                // adj: return res                                                            <L 162>
            }
            wp::adj_abs(var_63, adj_63, adj_64);
            wp::adj_determinant(var_62, adj_62, adj_63);
            // adj: if wp.abs(wp.determinant(m)) < tiny:                                      <L 161>
            wp::adj_mat_t(var_53, var_54, var_55, var_56, var_57, var_58, var_59, var_60, var_61, adj_53, adj_54, adj_55, adj_56, adj_57, adj_58, adj_59, adj_60, adj_61, adj_62);
            wp::adj_dot(var_7, var_13, adj_7, adj_13, adj_61);
            wp::adj_dot(var_7, var_11, adj_7, adj_11, adj_60);
            wp::adj_dot(var_7, var_9, adj_7, adj_9, adj_59);
            // adj: wp.dot(n_c, e_a), wp.dot(n_c, e_b), wp.dot(n_c, e_c),                     <L 159>
            wp::adj_dot(var_6, var_13, adj_6, adj_13, adj_58);
            wp::adj_dot(var_6, var_11, adj_6, adj_11, adj_57);
            wp::adj_dot(var_6, var_9, adj_6, adj_9, adj_56);
            // adj: wp.dot(n_b, e_a), wp.dot(n_b, e_b), wp.dot(n_b, e_c),                     <L 158>
            wp::adj_dot(var_5, var_13, adj_5, adj_13, adj_55);
            wp::adj_dot(var_5, var_11, adj_5, adj_11, adj_54);
            wp::adj_dot(var_5, var_9, adj_5, adj_9, adj_53);
            // adj: wp.dot(n_a, e_a), wp.dot(n_a, e_b), wp.dot(n_a, e_c),                     <L 157>
            // adj: m = wp.mat33d(                                                            <L 156>
        }
        if (var_34) {
            wp::adj_vec_t(var_47, var_51, var_0, adj_47, adj_51, adj_0, adj_52);
            wp::adj_div(var_50, var_41, var_51, adj_50, adj_41, adj_51);
            wp::adj_sub(var_48, var_49, adj_48, adj_49, adj_50);
            wp::adj_mul(var_37, var_17, adj_37, adj_17, adj_49);
            wp::adj_mul(var_35, var_21, adj_35, adj_21, adj_48);
            wp::adj_div(var_46, var_41, var_47, adj_46, adj_41, adj_47);
            wp::adj_sub(var_44, var_45, adj_44, adj_45, adj_46);
            wp::adj_mul(var_36, var_21, adj_36, adj_21, adj_45);
            wp::adj_mul(var_38, var_17, adj_38, adj_17, adj_44);
            // adj: dl = wp.vec3d((m22 * r_a - m12 * r_b) / det2, (m11 * r_b - m21 * r_a) / det2, zero)  <L 154>
            if (var_43) {
                label1:;
                adj_2 += adj_ret;
                // adj: return res                                                            <L 153>
            }
            wp::adj_abs(var_41, adj_41, adj_42);
            // adj: if wp.abs(det2) < tiny:                                                   <L 152>
            wp::adj_sub(var_39, var_40, adj_39, adj_40, adj_41);
            wp::adj_mul(var_36, var_37, adj_36, adj_37, adj_40);
            wp::adj_mul(var_35, var_38, adj_35, adj_38, adj_39);
            // adj: det2 = m11 * m22 - m12 * m21                                              <L 151>
            wp::adj_dot(var_6, var_11, adj_6, adj_11, adj_38);
            // adj: m22 = wp.dot(n_b, e_b)                                                    <L 150>
            wp::adj_dot(var_6, var_9, adj_6, adj_9, adj_37);
            // adj: m21 = wp.dot(n_b, e_a)                                                    <L 149>
            wp::adj_dot(var_5, var_11, adj_5, adj_11, adj_36);
            // adj: m12 = wp.dot(n_a, e_b)                                                    <L 148>
            wp::adj_dot(var_5, var_9, adj_5, adj_9, adj_35);
            // adj: m11 = wp.dot(n_a, e_a)                                                    <L 147>
        }
        // adj: elif k == 2:                                                                  <L 146>
    }
    if (var_28) {
        wp::adj_vec_t(var_31, var_0, var_0, adj_31, adj_0, adj_0, adj_32);
        wp::adj_div(var_17, var_29, var_31, adj_17, adj_29, adj_31);
        // adj: dl = wp.vec3d(r_a / m11, zero, zero)                                          <L 145>
        if (var_30) {
            label0:;
            adj_2 += adj_ret;
            // adj: return res                                                                <L 144>
        }
        // adj: if m11 < tiny:                                                                <L 143>
        wp::adj_dot(var_5, var_9, adj_5, adj_9, adj_29);
        // adj: m11 = wp.dot(n_a, e_a)                                                        <L 142>
    }
    // adj: if k == 1:                                                                        <L 141>
    wp::adj_vec_t(var_0, var_0, var_0, adj_0, adj_0, adj_0, adj_26);
    // adj: dl = wp.vec3d(zero, zero, zero)                                                   <L 140>
    wp::adj_div(var_24, var_scale, var_25, adj_24, adj_scale, adj_25);
    wp::adj_sub(var_22, var_23, adj_22, adj_23, adj_24);
    adj_plane_limit_0(var_c, var_k_mc, var_t, adj_c, adj_k_mc, adj_t, adj_23);
    wp::adj_dot(var_7, var_s_tr, adj_7, adj_s_tr, adj_22);
    // adj: r_c = (wp.dot(n_c, s_tr) - plane_limit(c, k_mc, t)) / scale                       <L 139>
    wp::adj_div(var_20, var_scale, var_21, adj_20, adj_scale, adj_21);
    wp::adj_sub(var_18, var_19, adj_18, adj_19, adj_20);
    adj_plane_limit_0(var_b, var_k_mc, var_t, adj_b, adj_k_mc, adj_t, adj_19);
    wp::adj_dot(var_6, var_s_tr, adj_6, adj_s_tr, adj_18);
    // adj: r_b = (wp.dot(n_b, s_tr) - plane_limit(b, k_mc, t)) / scale                       <L 138>
    wp::adj_div(var_16, var_scale, var_17, adj_16, adj_scale, adj_17);
    wp::adj_sub(var_14, var_15, adj_14, adj_15, adj_16);
    adj_plane_limit_0(var_a, var_k_mc, var_t, adj_a, adj_k_mc, adj_t, adj_15);
    wp::adj_dot(var_5, var_s_tr, adj_5, adj_s_tr, adj_14);
    // adj: r_a = (wp.dot(n_a, s_tr) - plane_limit(a, k_mc, t)) / scale                       <L 137>
    adj_elastic_direction_0(var_12, var_lam_over_2g, adj_12, adj_lam_over_2g, adj_13);
    adj_plane_normal_0(var_c, var_sin_psi, adj_c, adj_sin_psi, adj_12);
    // adj: e_c = elastic_direction(plane_normal(c, sin_psi), lam_over_2g)                    <L 136>
    adj_elastic_direction_0(var_10, var_lam_over_2g, adj_10, adj_lam_over_2g, adj_11);
    adj_plane_normal_0(var_b, var_sin_psi, adj_b, adj_sin_psi, adj_10);
    // adj: e_b = elastic_direction(plane_normal(b, sin_psi), lam_over_2g)                    <L 135>
    adj_elastic_direction_0(var_8, var_lam_over_2g, adj_8, adj_lam_over_2g, adj_9);
    adj_plane_normal_0(var_a, var_sin_psi, adj_a, adj_sin_psi, adj_8);
    // adj: e_a = elastic_direction(plane_normal(a, sin_psi), lam_over_2g)                    <L 134>
    adj_plane_normal_0(var_c, var_sin_phi, adj_c, adj_sin_phi, adj_7);
    // adj: n_c = plane_normal(c, sin_phi)                                                    <L 132>
    adj_plane_normal_0(var_b, var_sin_phi, adj_b, adj_sin_phi, adj_6);
    // adj: n_b = plane_normal(b, sin_phi)                                                    <L 131>
    adj_plane_normal_0(var_a, var_sin_phi, adj_a, adj_sin_phi, adj_5);
    // adj: n_a = plane_normal(a, sin_phi)                                                    <L 130>
    adj_2.active = {};
    // adj: res.active = FALLBACK                                                             <L 129>
    adj_3 += adj_2.dlam;
    adj_2.dlam = {};
    wp::adj_vec_t(var_0, var_0, var_0, adj_0, adj_0, adj_0, adj_3);
    // adj: res.dlam = wp.vec3d(zero, zero, zero)                                             <L 128>
    adj_s_tr += adj_2.stress;
    adj_2.stress = {};
    // adj: res.stress = s_tr                                                                 <L 127>
    // adj: res = ReturnResult()                                                              <L 126>
    // adj: tiny = wp.float64(1.0e-12)                                                        <L 125>
    // adj: zero = wp.float64(0.0)                                                            <L 124>
    // adj: def try_active_set(                                                               <L 110>
    return;
}


// /work/main/src/matgns/mpm/return_mapping.py:191
static void adj_mohr_coulomb_return_0(
    wp::vec_t<3, wp::float64> var_s_tr,
    wp::float64 var_sin_phi,
    wp::float64 var_sin_psi,
    wp::float64 var_k_mc,
    wp::float64 var_t,
    wp::float64 var_lam_over_2g,
    wp::vec_t<3, wp::float64> & adj_s_tr,
    wp::float64 & adj_sin_phi,
    wp::float64 & adj_sin_psi,
    wp::float64 & adj_k_mc,
    wp::float64 & adj_t,
    wp::float64 & adj_lam_over_2g,
    ReturnResult_9c597d10 & adj_ret)
{
    //---------
    // primal vars
    wp::float64 var_0;
    const wp::int32 var_1 = 0;
    wp::float64 var_2;
    wp::float64 var_3;
    const wp::int32 var_4 = 2;
    wp::float64 var_5;
    wp::float64 var_6;
    wp::float64 var_7;
    wp::float64 var_8;
    wp::float64 var_9;
    wp::float64 var_10;
    ReturnResult_9c597d10 var_11;
    wp::float64 var_12;
    wp::float64 var_13;
    wp::float64 var_14;
    wp::vec_t<3, wp::float64> var_15;
    const wp::int32 var_16 = 0;
    wp::float64 var_17;
    wp::float64 var_18;
    wp::float64 var_19;
    bool var_20;
    wp::int32 var_21;
    const wp::int32 var_22 = 0;
    wp::int32 var_23;
    const wp::int32 var_24 = 1;
    wp::int32 var_25;
    const wp::int32 var_26 = 1;
    bool var_27;
    const wp::int32 var_28 = 1;
    ReturnResult_9c597d10 var_29;
    wp::int32* var_30;
    const wp::int32 var_31 = 0;
    bool var_32;
    wp::int32 var_33;
    ReturnResult_9c597d10 var_34;
    const wp::int32 var_35 = 1;
    wp::int32 var_36;
    const wp::int32 var_37 = 1;
    wp::int32 var_38;
    const wp::int32 var_39 = 1;
    bool var_40;
    const wp::int32 var_41 = 1;
    ReturnResult_9c597d10 var_42;
    wp::int32* var_43;
    const wp::int32 var_44 = 0;
    bool var_45;
    wp::int32 var_46;
    ReturnResult_9c597d10 var_47;
    const wp::int32 var_48 = 2;
    wp::int32 var_49;
    const wp::int32 var_50 = 1;
    wp::int32 var_51;
    const wp::int32 var_52 = 1;
    bool var_53;
    const wp::int32 var_54 = 1;
    ReturnResult_9c597d10 var_55;
    wp::int32* var_56;
    const wp::int32 var_57 = 0;
    bool var_58;
    wp::int32 var_59;
    ReturnResult_9c597d10 var_60;
    const wp::int32 var_61 = 3;
    wp::int32 var_62;
    const wp::int32 var_63 = 1;
    wp::int32 var_64;
    const wp::int32 var_65 = 1;
    bool var_66;
    const wp::int32 var_67 = 1;
    ReturnResult_9c597d10 var_68;
    wp::int32* var_69;
    const wp::int32 var_70 = 0;
    bool var_71;
    wp::int32 var_72;
    ReturnResult_9c597d10 var_73;
    const wp::int32 var_74 = 4;
    wp::int32 var_75;
    const wp::int32 var_76 = 1;
    wp::int32 var_77;
    const wp::int32 var_78 = 1;
    bool var_79;
    const wp::int32 var_80 = 1;
    ReturnResult_9c597d10 var_81;
    wp::int32* var_82;
    const wp::int32 var_83 = 0;
    bool var_84;
    wp::int32 var_85;
    ReturnResult_9c597d10 var_86;
    const wp::int32 var_87 = 5;
    wp::int32 var_88;
    const wp::int32 var_89 = 1;
    wp::int32 var_90;
    const wp::int32 var_91 = 1;
    bool var_92;
    const wp::int32 var_93 = 1;
    ReturnResult_9c597d10 var_94;
    wp::int32* var_95;
    const wp::int32 var_96 = 0;
    bool var_97;
    wp::int32 var_98;
    ReturnResult_9c597d10 var_99;
    const wp::int32 var_100 = 0;
    const wp::int32 var_101 = 1;
    wp::int32 var_102;
    const wp::int32 var_103 = 6;
    wp::range_t var_104;
    wp::int32 var_105;
    const wp::int32 var_106 = 1;
    wp::int32 var_107;
    const wp::int32 var_108 = 1;
    wp::int32 var_109;
    wp::int32 var_110;
    wp::int32 var_111;
    const wp::int32 var_112 = 0;
    bool var_113;
    const wp::int32 var_114 = 2;
    ReturnResult_9c597d10 var_115;
    wp::int32* var_116;
    const wp::int32 var_117 = 0;
    bool var_118;
    wp::int32 var_119;
    ReturnResult_9c597d10 var_120;
    const wp::int32 var_121 = 1;
    const wp::int32 var_122 = 1;
    wp::int32 var_123;
    const wp::int32 var_124 = 6;
    wp::range_t var_125;
    wp::int32 var_126;
    const wp::int32 var_127 = 1;
    wp::int32 var_128;
    const wp::int32 var_129 = 1;
    wp::int32 var_130;
    wp::int32 var_131;
    wp::int32 var_132;
    const wp::int32 var_133 = 0;
    bool var_134;
    const wp::int32 var_135 = 2;
    ReturnResult_9c597d10 var_136;
    wp::int32* var_137;
    const wp::int32 var_138 = 0;
    bool var_139;
    wp::int32 var_140;
    ReturnResult_9c597d10 var_141;
    const wp::int32 var_142 = 2;
    const wp::int32 var_143 = 1;
    wp::int32 var_144;
    const wp::int32 var_145 = 6;
    wp::range_t var_146;
    wp::int32 var_147;
    const wp::int32 var_148 = 1;
    wp::int32 var_149;
    const wp::int32 var_150 = 1;
    wp::int32 var_151;
    wp::int32 var_152;
    wp::int32 var_153;
    const wp::int32 var_154 = 0;
    bool var_155;
    const wp::int32 var_156 = 2;
    ReturnResult_9c597d10 var_157;
    wp::int32* var_158;
    const wp::int32 var_159 = 0;
    bool var_160;
    wp::int32 var_161;
    ReturnResult_9c597d10 var_162;
    const wp::int32 var_163 = 3;
    const wp::int32 var_164 = 1;
    wp::int32 var_165;
    const wp::int32 var_166 = 6;
    wp::range_t var_167;
    wp::int32 var_168;
    const wp::int32 var_169 = 1;
    wp::int32 var_170;
    const wp::int32 var_171 = 1;
    wp::int32 var_172;
    wp::int32 var_173;
    wp::int32 var_174;
    const wp::int32 var_175 = 0;
    bool var_176;
    const wp::int32 var_177 = 2;
    ReturnResult_9c597d10 var_178;
    wp::int32* var_179;
    const wp::int32 var_180 = 0;
    bool var_181;
    wp::int32 var_182;
    ReturnResult_9c597d10 var_183;
    const wp::int32 var_184 = 4;
    const wp::int32 var_185 = 1;
    wp::int32 var_186;
    const wp::int32 var_187 = 6;
    wp::range_t var_188;
    wp::int32 var_189;
    const wp::int32 var_190 = 1;
    wp::int32 var_191;
    const wp::int32 var_192 = 1;
    wp::int32 var_193;
    wp::int32 var_194;
    wp::int32 var_195;
    const wp::int32 var_196 = 0;
    bool var_197;
    const wp::int32 var_198 = 2;
    ReturnResult_9c597d10 var_199;
    wp::int32* var_200;
    const wp::int32 var_201 = 0;
    bool var_202;
    wp::int32 var_203;
    ReturnResult_9c597d10 var_204;
    const wp::int32 var_205 = 5;
    const wp::int32 var_206 = 1;
    wp::int32 var_207;
    const wp::int32 var_208 = 6;
    wp::range_t var_209;
    wp::int32 var_210;
    const wp::int32 var_211 = 1;
    wp::int32 var_212;
    const wp::int32 var_213 = 1;
    wp::int32 var_214;
    wp::int32 var_215;
    wp::int32 var_216;
    const wp::int32 var_217 = 0;
    bool var_218;
    const wp::int32 var_219 = 2;
    ReturnResult_9c597d10 var_220;
    wp::int32* var_221;
    const wp::int32 var_222 = 0;
    bool var_223;
    wp::int32 var_224;
    ReturnResult_9c597d10 var_225;
    const wp::int32 var_226 = 0;
    const wp::int32 var_227 = 1;
    wp::int32 var_228;
    const wp::int32 var_229 = 6;
    wp::range_t var_230;
    wp::int32 var_231;
    const wp::int32 var_232 = 1;
    wp::int32 var_233;
    const wp::int32 var_234 = 6;
    wp::range_t var_235;
    wp::int32 var_236;
    const wp::int32 var_237 = 1;
    wp::int32 var_238;
    const wp::int32 var_239 = 1;
    wp::int32 var_240;
    wp::int32 var_241;
    const wp::int32 var_242 = 1;
    wp::int32 var_243;
    wp::int32 var_244;
    wp::int32 var_245;
    const wp::int32 var_246 = 0;
    bool var_247;
    const wp::int32 var_248 = 3;
    ReturnResult_9c597d10 var_249;
    wp::int32* var_250;
    const wp::int32 var_251 = 0;
    bool var_252;
    wp::int32 var_253;
    ReturnResult_9c597d10 var_254;
    const wp::int32 var_255 = 1;
    const wp::int32 var_256 = 1;
    wp::int32 var_257;
    const wp::int32 var_258 = 6;
    wp::range_t var_259;
    wp::int32 var_260;
    const wp::int32 var_261 = 1;
    wp::int32 var_262;
    const wp::int32 var_263 = 6;
    wp::range_t var_264;
    wp::int32 var_265;
    const wp::int32 var_266 = 1;
    wp::int32 var_267;
    const wp::int32 var_268 = 1;
    wp::int32 var_269;
    wp::int32 var_270;
    const wp::int32 var_271 = 1;
    wp::int32 var_272;
    wp::int32 var_273;
    wp::int32 var_274;
    const wp::int32 var_275 = 0;
    bool var_276;
    const wp::int32 var_277 = 3;
    ReturnResult_9c597d10 var_278;
    wp::int32* var_279;
    const wp::int32 var_280 = 0;
    bool var_281;
    wp::int32 var_282;
    ReturnResult_9c597d10 var_283;
    const wp::int32 var_284 = 2;
    const wp::int32 var_285 = 1;
    wp::int32 var_286;
    const wp::int32 var_287 = 6;
    wp::range_t var_288;
    wp::int32 var_289;
    const wp::int32 var_290 = 1;
    wp::int32 var_291;
    const wp::int32 var_292 = 6;
    wp::range_t var_293;
    wp::int32 var_294;
    const wp::int32 var_295 = 1;
    wp::int32 var_296;
    const wp::int32 var_297 = 1;
    wp::int32 var_298;
    wp::int32 var_299;
    const wp::int32 var_300 = 1;
    wp::int32 var_301;
    wp::int32 var_302;
    wp::int32 var_303;
    const wp::int32 var_304 = 0;
    bool var_305;
    const wp::int32 var_306 = 3;
    ReturnResult_9c597d10 var_307;
    wp::int32* var_308;
    const wp::int32 var_309 = 0;
    bool var_310;
    wp::int32 var_311;
    ReturnResult_9c597d10 var_312;
    const wp::int32 var_313 = 3;
    const wp::int32 var_314 = 1;
    wp::int32 var_315;
    const wp::int32 var_316 = 6;
    wp::range_t var_317;
    wp::int32 var_318;
    const wp::int32 var_319 = 1;
    wp::int32 var_320;
    const wp::int32 var_321 = 6;
    wp::range_t var_322;
    wp::int32 var_323;
    const wp::int32 var_324 = 1;
    wp::int32 var_325;
    const wp::int32 var_326 = 1;
    wp::int32 var_327;
    wp::int32 var_328;
    const wp::int32 var_329 = 1;
    wp::int32 var_330;
    wp::int32 var_331;
    wp::int32 var_332;
    const wp::int32 var_333 = 0;
    bool var_334;
    const wp::int32 var_335 = 3;
    ReturnResult_9c597d10 var_336;
    wp::int32* var_337;
    const wp::int32 var_338 = 0;
    bool var_339;
    wp::int32 var_340;
    ReturnResult_9c597d10 var_341;
    const wp::int32 var_342 = 4;
    const wp::int32 var_343 = 1;
    wp::int32 var_344;
    const wp::int32 var_345 = 6;
    wp::range_t var_346;
    wp::int32 var_347;
    const wp::int32 var_348 = 1;
    wp::int32 var_349;
    const wp::int32 var_350 = 6;
    wp::range_t var_351;
    wp::int32 var_352;
    const wp::int32 var_353 = 1;
    wp::int32 var_354;
    const wp::int32 var_355 = 1;
    wp::int32 var_356;
    wp::int32 var_357;
    const wp::int32 var_358 = 1;
    wp::int32 var_359;
    wp::int32 var_360;
    wp::int32 var_361;
    const wp::int32 var_362 = 0;
    bool var_363;
    const wp::int32 var_364 = 3;
    ReturnResult_9c597d10 var_365;
    wp::int32* var_366;
    const wp::int32 var_367 = 0;
    bool var_368;
    wp::int32 var_369;
    ReturnResult_9c597d10 var_370;
    const wp::int32 var_371 = 5;
    const wp::int32 var_372 = 1;
    wp::int32 var_373;
    const wp::int32 var_374 = 6;
    wp::range_t var_375;
    wp::int32 var_376;
    const wp::int32 var_377 = 1;
    wp::int32 var_378;
    const wp::int32 var_379 = 6;
    wp::range_t var_380;
    wp::int32 var_381;
    const wp::int32 var_382 = 1;
    wp::int32 var_383;
    const wp::int32 var_384 = 1;
    wp::int32 var_385;
    wp::int32 var_386;
    const wp::int32 var_387 = 1;
    wp::int32 var_388;
    wp::int32 var_389;
    wp::int32 var_390;
    const wp::int32 var_391 = 0;
    bool var_392;
    const wp::int32 var_393 = 3;
    ReturnResult_9c597d10 var_394;
    wp::int32* var_395;
    const wp::int32 var_396 = 0;
    bool var_397;
    wp::int32 var_398;
    ReturnResult_9c597d10 var_399;
    wp::vec_t<3, wp::float64> var_400;
    wp::float64 var_401;
    wp::float64 var_402;
    wp::float64 var_403;
    wp::vec_t<3, wp::float64> var_404;
    const wp::int32 var_405 = -1;
    //---------
    // dual vars
    wp::float64 adj_0 = {};
    wp::int32 adj_1 = {};
    wp::float64 adj_2 = {};
    wp::float64 adj_3 = {};
    wp::int32 adj_4 = {};
    wp::float64 adj_5 = {};
    wp::float64 adj_6 = {};
    wp::float64 adj_7 = {};
    wp::float64 adj_8 = {};
    wp::float64 adj_9 = {};
    wp::float64 adj_10 = {};
    ReturnResult_9c597d10 adj_11 = {};
    wp::float64 adj_12 = {};
    wp::float64 adj_13 = {};
    wp::float64 adj_14 = {};
    wp::vec_t<3, wp::float64> adj_15 = {};
    wp::int32 adj_16 = {};
    wp::float64 adj_17 = {};
    wp::float64 adj_18 = {};
    wp::float64 adj_19 = {};
    bool adj_20 = {};
    wp::int32 adj_21 = {};
    wp::int32 adj_22 = {};
    wp::int32 adj_23 = {};
    wp::int32 adj_24 = {};
    wp::int32 adj_25 = {};
    wp::int32 adj_26 = {};
    bool adj_27 = {};
    wp::int32 adj_28 = {};
    ReturnResult_9c597d10 adj_29 = {};
    wp::int32 adj_30 = {};
    wp::int32 adj_31 = {};
    bool adj_32 = {};
    wp::int32 adj_33 = {};
    ReturnResult_9c597d10 adj_34 = {};
    wp::int32 adj_35 = {};
    wp::int32 adj_36 = {};
    wp::int32 adj_37 = {};
    wp::int32 adj_38 = {};
    wp::int32 adj_39 = {};
    bool adj_40 = {};
    wp::int32 adj_41 = {};
    ReturnResult_9c597d10 adj_42 = {};
    wp::int32 adj_43 = {};
    wp::int32 adj_44 = {};
    bool adj_45 = {};
    wp::int32 adj_46 = {};
    ReturnResult_9c597d10 adj_47 = {};
    wp::int32 adj_48 = {};
    wp::int32 adj_49 = {};
    wp::int32 adj_50 = {};
    wp::int32 adj_51 = {};
    wp::int32 adj_52 = {};
    bool adj_53 = {};
    wp::int32 adj_54 = {};
    ReturnResult_9c597d10 adj_55 = {};
    wp::int32 adj_56 = {};
    wp::int32 adj_57 = {};
    bool adj_58 = {};
    wp::int32 adj_59 = {};
    ReturnResult_9c597d10 adj_60 = {};
    wp::int32 adj_61 = {};
    wp::int32 adj_62 = {};
    wp::int32 adj_63 = {};
    wp::int32 adj_64 = {};
    wp::int32 adj_65 = {};
    bool adj_66 = {};
    wp::int32 adj_67 = {};
    ReturnResult_9c597d10 adj_68 = {};
    wp::int32 adj_69 = {};
    wp::int32 adj_70 = {};
    bool adj_71 = {};
    wp::int32 adj_72 = {};
    ReturnResult_9c597d10 adj_73 = {};
    wp::int32 adj_74 = {};
    wp::int32 adj_75 = {};
    wp::int32 adj_76 = {};
    wp::int32 adj_77 = {};
    wp::int32 adj_78 = {};
    bool adj_79 = {};
    wp::int32 adj_80 = {};
    ReturnResult_9c597d10 adj_81 = {};
    wp::int32 adj_82 = {};
    wp::int32 adj_83 = {};
    bool adj_84 = {};
    wp::int32 adj_85 = {};
    ReturnResult_9c597d10 adj_86 = {};
    wp::int32 adj_87 = {};
    wp::int32 adj_88 = {};
    wp::int32 adj_89 = {};
    wp::int32 adj_90 = {};
    wp::int32 adj_91 = {};
    bool adj_92 = {};
    wp::int32 adj_93 = {};
    ReturnResult_9c597d10 adj_94 = {};
    wp::int32 adj_95 = {};
    wp::int32 adj_96 = {};
    bool adj_97 = {};
    wp::int32 adj_98 = {};
    ReturnResult_9c597d10 adj_99 = {};
    wp::int32 adj_100 = {};
    wp::int32 adj_101 = {};
    wp::int32 adj_102 = {};
    wp::int32 adj_103 = {};
    wp::range_t adj_104 = {};
    wp::int32 adj_105 = {};
    wp::int32 adj_106 = {};
    wp::int32 adj_107 = {};
    wp::int32 adj_108 = {};
    wp::int32 adj_109 = {};
    wp::int32 adj_110 = {};
    wp::int32 adj_111 = {};
    wp::int32 adj_112 = {};
    bool adj_113 = {};
    wp::int32 adj_114 = {};
    ReturnResult_9c597d10 adj_115 = {};
    wp::int32 adj_116 = {};
    wp::int32 adj_117 = {};
    bool adj_118 = {};
    wp::int32 adj_119 = {};
    ReturnResult_9c597d10 adj_120 = {};
    wp::int32 adj_121 = {};
    wp::int32 adj_122 = {};
    wp::int32 adj_123 = {};
    wp::int32 adj_124 = {};
    wp::range_t adj_125 = {};
    wp::int32 adj_126 = {};
    wp::int32 adj_127 = {};
    wp::int32 adj_128 = {};
    wp::int32 adj_129 = {};
    wp::int32 adj_130 = {};
    wp::int32 adj_131 = {};
    wp::int32 adj_132 = {};
    wp::int32 adj_133 = {};
    bool adj_134 = {};
    wp::int32 adj_135 = {};
    ReturnResult_9c597d10 adj_136 = {};
    wp::int32 adj_137 = {};
    wp::int32 adj_138 = {};
    bool adj_139 = {};
    wp::int32 adj_140 = {};
    ReturnResult_9c597d10 adj_141 = {};
    wp::int32 adj_142 = {};
    wp::int32 adj_143 = {};
    wp::int32 adj_144 = {};
    wp::int32 adj_145 = {};
    wp::range_t adj_146 = {};
    wp::int32 adj_147 = {};
    wp::int32 adj_148 = {};
    wp::int32 adj_149 = {};
    wp::int32 adj_150 = {};
    wp::int32 adj_151 = {};
    wp::int32 adj_152 = {};
    wp::int32 adj_153 = {};
    wp::int32 adj_154 = {};
    bool adj_155 = {};
    wp::int32 adj_156 = {};
    ReturnResult_9c597d10 adj_157 = {};
    wp::int32 adj_158 = {};
    wp::int32 adj_159 = {};
    bool adj_160 = {};
    wp::int32 adj_161 = {};
    ReturnResult_9c597d10 adj_162 = {};
    wp::int32 adj_163 = {};
    wp::int32 adj_164 = {};
    wp::int32 adj_165 = {};
    wp::int32 adj_166 = {};
    wp::range_t adj_167 = {};
    wp::int32 adj_168 = {};
    wp::int32 adj_169 = {};
    wp::int32 adj_170 = {};
    wp::int32 adj_171 = {};
    wp::int32 adj_172 = {};
    wp::int32 adj_173 = {};
    wp::int32 adj_174 = {};
    wp::int32 adj_175 = {};
    bool adj_176 = {};
    wp::int32 adj_177 = {};
    ReturnResult_9c597d10 adj_178 = {};
    wp::int32 adj_179 = {};
    wp::int32 adj_180 = {};
    bool adj_181 = {};
    wp::int32 adj_182 = {};
    ReturnResult_9c597d10 adj_183 = {};
    wp::int32 adj_184 = {};
    wp::int32 adj_185 = {};
    wp::int32 adj_186 = {};
    wp::int32 adj_187 = {};
    wp::range_t adj_188 = {};
    wp::int32 adj_189 = {};
    wp::int32 adj_190 = {};
    wp::int32 adj_191 = {};
    wp::int32 adj_192 = {};
    wp::int32 adj_193 = {};
    wp::int32 adj_194 = {};
    wp::int32 adj_195 = {};
    wp::int32 adj_196 = {};
    bool adj_197 = {};
    wp::int32 adj_198 = {};
    ReturnResult_9c597d10 adj_199 = {};
    wp::int32 adj_200 = {};
    wp::int32 adj_201 = {};
    bool adj_202 = {};
    wp::int32 adj_203 = {};
    ReturnResult_9c597d10 adj_204 = {};
    wp::int32 adj_205 = {};
    wp::int32 adj_206 = {};
    wp::int32 adj_207 = {};
    wp::int32 adj_208 = {};
    wp::range_t adj_209 = {};
    wp::int32 adj_210 = {};
    wp::int32 adj_211 = {};
    wp::int32 adj_212 = {};
    wp::int32 adj_213 = {};
    wp::int32 adj_214 = {};
    wp::int32 adj_215 = {};
    wp::int32 adj_216 = {};
    wp::int32 adj_217 = {};
    bool adj_218 = {};
    wp::int32 adj_219 = {};
    ReturnResult_9c597d10 adj_220 = {};
    wp::int32 adj_221 = {};
    wp::int32 adj_222 = {};
    bool adj_223 = {};
    wp::int32 adj_224 = {};
    ReturnResult_9c597d10 adj_225 = {};
    wp::int32 adj_226 = {};
    wp::int32 adj_227 = {};
    wp::int32 adj_228 = {};
    wp::int32 adj_229 = {};
    wp::range_t adj_230 = {};
    wp::int32 adj_231 = {};
    wp::int32 adj_232 = {};
    wp::int32 adj_233 = {};
    wp::int32 adj_234 = {};
    wp::range_t adj_235 = {};
    wp::int32 adj_236 = {};
    wp::int32 adj_237 = {};
    wp::int32 adj_238 = {};
    wp::int32 adj_239 = {};
    wp::int32 adj_240 = {};
    wp::int32 adj_241 = {};
    wp::int32 adj_242 = {};
    wp::int32 adj_243 = {};
    wp::int32 adj_244 = {};
    wp::int32 adj_245 = {};
    wp::int32 adj_246 = {};
    bool adj_247 = {};
    wp::int32 adj_248 = {};
    ReturnResult_9c597d10 adj_249 = {};
    wp::int32 adj_250 = {};
    wp::int32 adj_251 = {};
    bool adj_252 = {};
    wp::int32 adj_253 = {};
    ReturnResult_9c597d10 adj_254 = {};
    wp::int32 adj_255 = {};
    wp::int32 adj_256 = {};
    wp::int32 adj_257 = {};
    wp::int32 adj_258 = {};
    wp::range_t adj_259 = {};
    wp::int32 adj_260 = {};
    wp::int32 adj_261 = {};
    wp::int32 adj_262 = {};
    wp::int32 adj_263 = {};
    wp::range_t adj_264 = {};
    wp::int32 adj_265 = {};
    wp::int32 adj_266 = {};
    wp::int32 adj_267 = {};
    wp::int32 adj_268 = {};
    wp::int32 adj_269 = {};
    wp::int32 adj_270 = {};
    wp::int32 adj_271 = {};
    wp::int32 adj_272 = {};
    wp::int32 adj_273 = {};
    wp::int32 adj_274 = {};
    wp::int32 adj_275 = {};
    bool adj_276 = {};
    wp::int32 adj_277 = {};
    ReturnResult_9c597d10 adj_278 = {};
    wp::int32 adj_279 = {};
    wp::int32 adj_280 = {};
    bool adj_281 = {};
    wp::int32 adj_282 = {};
    ReturnResult_9c597d10 adj_283 = {};
    wp::int32 adj_284 = {};
    wp::int32 adj_285 = {};
    wp::int32 adj_286 = {};
    wp::int32 adj_287 = {};
    wp::range_t adj_288 = {};
    wp::int32 adj_289 = {};
    wp::int32 adj_290 = {};
    wp::int32 adj_291 = {};
    wp::int32 adj_292 = {};
    wp::range_t adj_293 = {};
    wp::int32 adj_294 = {};
    wp::int32 adj_295 = {};
    wp::int32 adj_296 = {};
    wp::int32 adj_297 = {};
    wp::int32 adj_298 = {};
    wp::int32 adj_299 = {};
    wp::int32 adj_300 = {};
    wp::int32 adj_301 = {};
    wp::int32 adj_302 = {};
    wp::int32 adj_303 = {};
    wp::int32 adj_304 = {};
    bool adj_305 = {};
    wp::int32 adj_306 = {};
    ReturnResult_9c597d10 adj_307 = {};
    wp::int32 adj_308 = {};
    wp::int32 adj_309 = {};
    bool adj_310 = {};
    wp::int32 adj_311 = {};
    ReturnResult_9c597d10 adj_312 = {};
    wp::int32 adj_313 = {};
    wp::int32 adj_314 = {};
    wp::int32 adj_315 = {};
    wp::int32 adj_316 = {};
    wp::range_t adj_317 = {};
    wp::int32 adj_318 = {};
    wp::int32 adj_319 = {};
    wp::int32 adj_320 = {};
    wp::int32 adj_321 = {};
    wp::range_t adj_322 = {};
    wp::int32 adj_323 = {};
    wp::int32 adj_324 = {};
    wp::int32 adj_325 = {};
    wp::int32 adj_326 = {};
    wp::int32 adj_327 = {};
    wp::int32 adj_328 = {};
    wp::int32 adj_329 = {};
    wp::int32 adj_330 = {};
    wp::int32 adj_331 = {};
    wp::int32 adj_332 = {};
    wp::int32 adj_333 = {};
    bool adj_334 = {};
    wp::int32 adj_335 = {};
    ReturnResult_9c597d10 adj_336 = {};
    wp::int32 adj_337 = {};
    wp::int32 adj_338 = {};
    bool adj_339 = {};
    wp::int32 adj_340 = {};
    ReturnResult_9c597d10 adj_341 = {};
    wp::int32 adj_342 = {};
    wp::int32 adj_343 = {};
    wp::int32 adj_344 = {};
    wp::int32 adj_345 = {};
    wp::range_t adj_346 = {};
    wp::int32 adj_347 = {};
    wp::int32 adj_348 = {};
    wp::int32 adj_349 = {};
    wp::int32 adj_350 = {};
    wp::range_t adj_351 = {};
    wp::int32 adj_352 = {};
    wp::int32 adj_353 = {};
    wp::int32 adj_354 = {};
    wp::int32 adj_355 = {};
    wp::int32 adj_356 = {};
    wp::int32 adj_357 = {};
    wp::int32 adj_358 = {};
    wp::int32 adj_359 = {};
    wp::int32 adj_360 = {};
    wp::int32 adj_361 = {};
    wp::int32 adj_362 = {};
    bool adj_363 = {};
    wp::int32 adj_364 = {};
    ReturnResult_9c597d10 adj_365 = {};
    wp::int32 adj_366 = {};
    wp::int32 adj_367 = {};
    bool adj_368 = {};
    wp::int32 adj_369 = {};
    ReturnResult_9c597d10 adj_370 = {};
    wp::int32 adj_371 = {};
    wp::int32 adj_372 = {};
    wp::int32 adj_373 = {};
    wp::int32 adj_374 = {};
    wp::range_t adj_375 = {};
    wp::int32 adj_376 = {};
    wp::int32 adj_377 = {};
    wp::int32 adj_378 = {};
    wp::int32 adj_379 = {};
    wp::range_t adj_380 = {};
    wp::int32 adj_381 = {};
    wp::int32 adj_382 = {};
    wp::int32 adj_383 = {};
    wp::int32 adj_384 = {};
    wp::int32 adj_385 = {};
    wp::int32 adj_386 = {};
    wp::int32 adj_387 = {};
    wp::int32 adj_388 = {};
    wp::int32 adj_389 = {};
    wp::int32 adj_390 = {};
    wp::int32 adj_391 = {};
    bool adj_392 = {};
    wp::int32 adj_393 = {};
    ReturnResult_9c597d10 adj_394 = {};
    wp::int32 adj_395 = {};
    wp::int32 adj_396 = {};
    bool adj_397 = {};
    wp::int32 adj_398 = {};
    ReturnResult_9c597d10 adj_399 = {};
    wp::vec_t<3, wp::float64> adj_400 = {};
    wp::float64 adj_401 = {};
    wp::float64 adj_402 = {};
    wp::float64 adj_403 = {};
    wp::vec_t<3, wp::float64> adj_404 = {};
    wp::int32 adj_405 = {};
    //---------
    // forward
    // def mohr_coulomb_return(                                                               <L 192>
    // one = wp.float64(1.0)                                                                  <L 208>
    var_0 = 1.0;
    // scale = wp.max(wp.max(wp.abs(s_tr[0]), wp.abs(s_tr[2])), wp.max(wp.max(k_mc, t), one))       <L 209>
    var_2 = wp::extract(var_s_tr, var_1);
    var_3 = wp::abs(var_2);
    var_5 = wp::extract(var_s_tr, var_4);
    var_6 = wp::abs(var_5);
    var_7 = wp::max(var_3, var_6);
    var_8 = wp::max(var_k_mc, var_t);
    var_9 = wp::max(var_8, var_0);
    var_10 = wp::max(var_7, var_9);
    // res = ReturnResult()                                                                   <L 210>
    var_11 = ReturnResult_9c597d10();
    // res.stress = s_tr                                                                      <L 211>
    var_11.stress = var_s_tr;
    // res.dlam = wp.vec3d(wp.float64(0.0), wp.float64(0.0), wp.float64(0.0))                 <L 212>
    var_12 = 0.0;
    var_13 = 0.0;
    var_14 = 0.0;
    var_15 = wp::vec_t<3, wp::float64>(var_12, var_13, var_14);
    var_11.dlam = var_15;
    // res.active = ELASTIC                                                                   <L 213>
    var_11.active = var_16;
    // if yield_value(s_tr, sin_phi, k_mc, t) <= wp.float64(YIELD_TOL) * scale:               <L 214>
    var_17 = yield_value_0(var_s_tr, var_sin_phi, var_k_mc, var_t);
    var_18 = 1e-05;
    var_19 = wp::mul(var_18, var_10);
    var_20 = (var_17 <= var_19);
    if (var_20) {
        // return res                                                                         <L 215>
        goto label0;
    }
    // violated = violated_planes(s_tr, sin_phi, k_mc, t)                                     <L 216>
    var_21 = violated_planes_0(var_s_tr, var_sin_phi, var_k_mc, var_t);
    // for a in range(6):                                                                     <L 217>
    // if (violated >> a) & 1 == 1:                                                           <L 218>
    var_23 = wp::rshift(var_21, var_22);
    var_25 = wp::bit_and(var_23, var_24);
    var_27 = (var_25 == var_26);
    if (var_27) {
        // res = try_active_set(s_tr, a, a, a, 1, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)       <L 219>
        var_29 = try_active_set_0(var_s_tr, var_22, var_22, var_22, var_28, var_sin_phi, var_sin_psi, var_k_mc, var_t, var_lam_over_2g, var_10);
        // if res.active > 0:                                                                 <L 220>
        var_30 = &((var_29).active);
        var_33 = wp::load(var_30);
        var_32 = (var_33 > var_31);
        if (var_32) {
            // return res                                                                     <L 221>
            goto label1;
        }
    }
    var_34 = wp::where(var_27, var_29, var_11);
    // if (violated >> a) & 1 == 1:                                                           <L 218>
    var_36 = wp::rshift(var_21, var_35);
    var_38 = wp::bit_and(var_36, var_37);
    var_40 = (var_38 == var_39);
    if (var_40) {
        // res = try_active_set(s_tr, a, a, a, 1, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)       <L 219>
        var_42 = try_active_set_0(var_s_tr, var_35, var_35, var_35, var_41, var_sin_phi, var_sin_psi, var_k_mc, var_t, var_lam_over_2g, var_10);
        // if res.active > 0:                                                                 <L 220>
        var_43 = &((var_42).active);
        var_46 = wp::load(var_43);
        var_45 = (var_46 > var_44);
        if (var_45) {
            // return res                                                                     <L 221>
            goto label2;
        }
    }
    var_47 = wp::where(var_40, var_42, var_34);
    // if (violated >> a) & 1 == 1:                                                           <L 218>
    var_49 = wp::rshift(var_21, var_48);
    var_51 = wp::bit_and(var_49, var_50);
    var_53 = (var_51 == var_52);
    if (var_53) {
        // res = try_active_set(s_tr, a, a, a, 1, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)       <L 219>
        var_55 = try_active_set_0(var_s_tr, var_48, var_48, var_48, var_54, var_sin_phi, var_sin_psi, var_k_mc, var_t, var_lam_over_2g, var_10);
        // if res.active > 0:                                                                 <L 220>
        var_56 = &((var_55).active);
        var_59 = wp::load(var_56);
        var_58 = (var_59 > var_57);
        if (var_58) {
            // return res                                                                     <L 221>
            goto label3;
        }
    }
    var_60 = wp::where(var_53, var_55, var_47);
    // if (violated >> a) & 1 == 1:                                                           <L 218>
    var_62 = wp::rshift(var_21, var_61);
    var_64 = wp::bit_and(var_62, var_63);
    var_66 = (var_64 == var_65);
    if (var_66) {
        // res = try_active_set(s_tr, a, a, a, 1, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)       <L 219>
        var_68 = try_active_set_0(var_s_tr, var_61, var_61, var_61, var_67, var_sin_phi, var_sin_psi, var_k_mc, var_t, var_lam_over_2g, var_10);
        // if res.active > 0:                                                                 <L 220>
        var_69 = &((var_68).active);
        var_72 = wp::load(var_69);
        var_71 = (var_72 > var_70);
        if (var_71) {
            // return res                                                                     <L 221>
            goto label4;
        }
    }
    var_73 = wp::where(var_66, var_68, var_60);
    // if (violated >> a) & 1 == 1:                                                           <L 218>
    var_75 = wp::rshift(var_21, var_74);
    var_77 = wp::bit_and(var_75, var_76);
    var_79 = (var_77 == var_78);
    if (var_79) {
        // res = try_active_set(s_tr, a, a, a, 1, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)       <L 219>
        var_81 = try_active_set_0(var_s_tr, var_74, var_74, var_74, var_80, var_sin_phi, var_sin_psi, var_k_mc, var_t, var_lam_over_2g, var_10);
        // if res.active > 0:                                                                 <L 220>
        var_82 = &((var_81).active);
        var_85 = wp::load(var_82);
        var_84 = (var_85 > var_83);
        if (var_84) {
            // return res                                                                     <L 221>
            goto label5;
        }
    }
    var_86 = wp::where(var_79, var_81, var_73);
    // if (violated >> a) & 1 == 1:                                                           <L 218>
    var_88 = wp::rshift(var_21, var_87);
    var_90 = wp::bit_and(var_88, var_89);
    var_92 = (var_90 == var_91);
    if (var_92) {
        // res = try_active_set(s_tr, a, a, a, 1, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)       <L 219>
        var_94 = try_active_set_0(var_s_tr, var_87, var_87, var_87, var_93, var_sin_phi, var_sin_psi, var_k_mc, var_t, var_lam_over_2g, var_10);
        // if res.active > 0:                                                                 <L 220>
        var_95 = &((var_94).active);
        var_98 = wp::load(var_95);
        var_97 = (var_98 > var_96);
        if (var_97) {
            // return res                                                                     <L 221>
            goto label6;
        }
    }
    var_99 = wp::where(var_92, var_94, var_86);
    // for a in range(6):                                                                     <L 222>
    // for b in range(a + 1, 6):                                                              <L 223>
    var_102 = wp::add(var_100, var_101);
    var_104 = wp::range(var_102, var_103);
    // for b in range(a + 1, 6):                                                              <L 223>
    var_123 = wp::add(var_121, var_122);
    var_125 = wp::range(var_123, var_124);
    // for b in range(a + 1, 6):                                                              <L 223>
    var_144 = wp::add(var_142, var_143);
    var_146 = wp::range(var_144, var_145);
    // for b in range(a + 1, 6):                                                              <L 223>
    var_165 = wp::add(var_163, var_164);
    var_167 = wp::range(var_165, var_166);
    // for b in range(a + 1, 6):                                                              <L 223>
    var_186 = wp::add(var_184, var_185);
    var_188 = wp::range(var_186, var_187);
    // for b in range(a + 1, 6):                                                              <L 223>
    var_207 = wp::add(var_205, var_206);
    var_209 = wp::range(var_207, var_208);
    // for a in range(6):                                                                     <L 228>
    // for b in range(a + 1, 6):                                                              <L 229>
    var_228 = wp::add(var_226, var_227);
    var_230 = wp::range(var_228, var_229);
    // for b in range(a + 1, 6):                                                              <L 229>
    var_257 = wp::add(var_255, var_256);
    var_259 = wp::range(var_257, var_258);
    // for b in range(a + 1, 6):                                                              <L 229>
    var_286 = wp::add(var_284, var_285);
    var_288 = wp::range(var_286, var_287);
    // for b in range(a + 1, 6):                                                              <L 229>
    var_315 = wp::add(var_313, var_314);
    var_317 = wp::range(var_315, var_316);
    // for b in range(a + 1, 6):                                                              <L 229>
    var_344 = wp::add(var_342, var_343);
    var_346 = wp::range(var_344, var_345);
    // for b in range(a + 1, 6):                                                              <L 229>
    var_373 = wp::add(var_371, var_372);
    var_375 = wp::range(var_373, var_374);
    // res.stress = wp.vec3d(t, t, t)                                                         <L 237>
    var_400 = wp::vec_t<3, wp::float64>(var_t, var_t, var_t);
    var_99.stress = var_400;
    // res.dlam = wp.vec3d(wp.float64(0.0), wp.float64(0.0), wp.float64(0.0))                 <L 238>
    var_401 = 0.0;
    var_402 = 0.0;
    var_403 = 0.0;
    var_404 = wp::vec_t<3, wp::float64>(var_401, var_402, var_403);
    var_99.dlam = var_404;
    // res.active = FALLBACK                                                                  <L 239>
    var_99.active = var_405;
    // return res                                                                             <L 240>
    goto label55;
    //---------
    // reverse
    label55:;
    adj_99 += adj_ret;
    // adj: return res                                                                        <L 240>
    adj_99.active = {};
    // adj: res.active = FALLBACK                                                             <L 239>
    adj_404 += adj_99.dlam;
    adj_99.dlam = {};
    wp::adj_vec_t(var_401, var_402, var_403, adj_401, adj_402, adj_403, adj_404);
    // adj: res.dlam = wp.vec3d(wp.float64(0.0), wp.float64(0.0), wp.float64(0.0))            <L 238>
    adj_400 += adj_99.stress;
    adj_99.stress = {};
    wp::adj_vec_t(var_t, var_t, var_t, adj_t, adj_t, adj_t, adj_400);
    // adj: res.stress = wp.vec3d(t, t, t)                                                    <L 237>
    var_375 = wp::iter_reverse(var_375);
    start_for_50:;
        if (iter_cmp(var_375) == 0) goto end_for_50;
        var_376 = wp::iter_next(var_375);
    	adj_377 = {};
    	adj_378 = {};
    	adj_379 = {};
    	adj_380 = {};
    	adj_381 = {};
    	adj_382 = {};
    	adj_383 = {};
    	adj_384 = {};
    	adj_385 = {};
    	adj_386 = {};
    	adj_387 = {};
    	adj_388 = {};
    	adj_389 = {};
    	adj_390 = {};
    	adj_391 = {};
    	adj_392 = {};
    	adj_393 = {};
    	adj_394 = {};
    	adj_395 = {};
    	adj_396 = {};
    	adj_397 = {};
    	adj_398 = {};
    	adj_399 = {};
        // for c in range(b + 1, 6):                                                          <L 230>
        var_378 = wp::add(var_376, var_377);
        var_380 = wp::range(var_378, var_379);
        wp::assign(var_236, var_381);
        wp::adj_assign(var_236, var_381, adj_236, adj_381);
        var_380 = wp::iter_reverse(var_380);
        start_for_52:;
            if (iter_cmp(var_380) == 0) goto end_for_52;
            var_381 = wp::iter_next(var_380);
        	adj_382 = {};
        	adj_383 = {};
        	adj_384 = {};
        	adj_385 = {};
        	adj_386 = {};
        	adj_387 = {};
        	adj_388 = {};
        	adj_389 = {};
        	adj_390 = {};
        	adj_391 = {};
        	adj_392 = {};
        	adj_393 = {};
        	adj_394 = {};
        	adj_395 = {};
        	adj_396 = {};
        	adj_397 = {};
        	adj_398 = {};
        	adj_399 = {};
            // if (violated & ((1 << a) | (1 << b) | (1 << c))) != 0:                         <L 231>
            var_383 = wp::lshift(var_382, var_371);
            var_385 = wp::lshift(var_384, var_376);
            var_386 = wp::bit_or(var_383, var_385);
            var_388 = wp::lshift(var_387, var_381);
            var_389 = wp::bit_or(var_386, var_388);
            var_390 = wp::bit_and(var_21, var_389);
            var_392 = (var_390 != var_391);
            if (var_392) {
                // res = try_active_set(s_tr, a, b, c, 3, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)       <L 232>
                var_394 = try_active_set_0(var_s_tr, var_371, var_376, var_381, var_393, var_sin_phi, var_sin_psi, var_k_mc, var_t, var_lam_over_2g, var_10);
                // if res.active > 0:                                                         <L 233>
                var_395 = &((var_394).active);
                var_398 = wp::load(var_395);
                var_397 = (var_398 > var_396);
                if (var_397) {
                    // return res                                                             <L 234>
                    goto label54;
                }
            }
            var_399 = wp::where(var_392, var_394, var_99);
            wp::assign(var_99, var_399);
            wp::adj_assign(var_99, var_399, adj_99, adj_399);
            wp::adj_where(var_392, var_394, var_99, adj_392, adj_394, adj_99, adj_399);
            if (var_392) {
                if (var_397) {
                    label54:;
                    adj_394 += adj_ret;
                    // adj: return res                                                        <L 234>
                }
                adj_394.active = adj_395;
                // adj: if res.active > 0:                                                    <L 233>
                adj_try_active_set_0(var_s_tr, var_371, var_376, var_381, var_393, var_sin_phi, var_sin_psi, var_k_mc, var_t, var_lam_over_2g, var_10, adj_s_tr, adj_371, adj_376, adj_381, adj_393, adj_sin_phi, adj_sin_psi, adj_k_mc, adj_t, adj_lam_over_2g, adj_10, adj_394);
                // adj: res = try_active_set(s_tr, a, b, c, 3, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)  <L 232>
            }
            // adj: if (violated & ((1 << a) | (1 << b) | (1 << c))) != 0:                    <L 231>
        	goto start_for_52;
        end_for_52:;
        wp::adj_add(var_376, var_377, adj_376, adj_377, adj_378);
        // adj: for c in range(b + 1, 6):                                                     <L 230>
    	goto start_for_50;
    end_for_50:;
    wp::adj_add(var_371, var_372, adj_371, adj_372, adj_373);
    // adj: for b in range(a + 1, 6):                                                         <L 229>
    var_346 = wp::iter_reverse(var_346);
    start_for_45:;
        if (iter_cmp(var_346) == 0) goto end_for_45;
        var_347 = wp::iter_next(var_346);
    	adj_348 = {};
    	adj_349 = {};
    	adj_350 = {};
    	adj_351 = {};
    	adj_352 = {};
    	adj_353 = {};
    	adj_354 = {};
    	adj_355 = {};
    	adj_356 = {};
    	adj_357 = {};
    	adj_358 = {};
    	adj_359 = {};
    	adj_360 = {};
    	adj_361 = {};
    	adj_362 = {};
    	adj_363 = {};
    	adj_364 = {};
    	adj_365 = {};
    	adj_366 = {};
    	adj_367 = {};
    	adj_368 = {};
    	adj_369 = {};
    	adj_370 = {};
        // for c in range(b + 1, 6):                                                          <L 230>
        var_349 = wp::add(var_347, var_348);
        var_351 = wp::range(var_349, var_350);
        wp::assign(var_236, var_352);
        wp::adj_assign(var_236, var_352, adj_236, adj_352);
        var_351 = wp::iter_reverse(var_351);
        start_for_47:;
            if (iter_cmp(var_351) == 0) goto end_for_47;
            var_352 = wp::iter_next(var_351);
        	adj_353 = {};
        	adj_354 = {};
        	adj_355 = {};
        	adj_356 = {};
        	adj_357 = {};
        	adj_358 = {};
        	adj_359 = {};
        	adj_360 = {};
        	adj_361 = {};
        	adj_362 = {};
        	adj_363 = {};
        	adj_364 = {};
        	adj_365 = {};
        	adj_366 = {};
        	adj_367 = {};
        	adj_368 = {};
        	adj_369 = {};
        	adj_370 = {};
            // if (violated & ((1 << a) | (1 << b) | (1 << c))) != 0:                         <L 231>
            var_354 = wp::lshift(var_353, var_342);
            var_356 = wp::lshift(var_355, var_347);
            var_357 = wp::bit_or(var_354, var_356);
            var_359 = wp::lshift(var_358, var_352);
            var_360 = wp::bit_or(var_357, var_359);
            var_361 = wp::bit_and(var_21, var_360);
            var_363 = (var_361 != var_362);
            if (var_363) {
                // res = try_active_set(s_tr, a, b, c, 3, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)       <L 232>
                var_365 = try_active_set_0(var_s_tr, var_342, var_347, var_352, var_364, var_sin_phi, var_sin_psi, var_k_mc, var_t, var_lam_over_2g, var_10);
                // if res.active > 0:                                                         <L 233>
                var_366 = &((var_365).active);
                var_369 = wp::load(var_366);
                var_368 = (var_369 > var_367);
                if (var_368) {
                    // return res                                                             <L 234>
                    goto label49;
                }
            }
            var_370 = wp::where(var_363, var_365, var_99);
            wp::assign(var_99, var_370);
            wp::adj_assign(var_99, var_370, adj_99, adj_370);
            wp::adj_where(var_363, var_365, var_99, adj_363, adj_365, adj_99, adj_370);
            if (var_363) {
                if (var_368) {
                    label49:;
                    adj_365 += adj_ret;
                    // adj: return res                                                        <L 234>
                }
                adj_365.active = adj_366;
                // adj: if res.active > 0:                                                    <L 233>
                adj_try_active_set_0(var_s_tr, var_342, var_347, var_352, var_364, var_sin_phi, var_sin_psi, var_k_mc, var_t, var_lam_over_2g, var_10, adj_s_tr, adj_342, adj_347, adj_352, adj_364, adj_sin_phi, adj_sin_psi, adj_k_mc, adj_t, adj_lam_over_2g, adj_10, adj_365);
                // adj: res = try_active_set(s_tr, a, b, c, 3, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)  <L 232>
            }
            // adj: if (violated & ((1 << a) | (1 << b) | (1 << c))) != 0:                    <L 231>
        	goto start_for_47;
        end_for_47:;
        wp::adj_add(var_347, var_348, adj_347, adj_348, adj_349);
        // adj: for c in range(b + 1, 6):                                                     <L 230>
    	goto start_for_45;
    end_for_45:;
    wp::adj_add(var_342, var_343, adj_342, adj_343, adj_344);
    // adj: for b in range(a + 1, 6):                                                         <L 229>
    var_317 = wp::iter_reverse(var_317);
    start_for_40:;
        if (iter_cmp(var_317) == 0) goto end_for_40;
        var_318 = wp::iter_next(var_317);
    	adj_319 = {};
    	adj_320 = {};
    	adj_321 = {};
    	adj_322 = {};
    	adj_323 = {};
    	adj_324 = {};
    	adj_325 = {};
    	adj_326 = {};
    	adj_327 = {};
    	adj_328 = {};
    	adj_329 = {};
    	adj_330 = {};
    	adj_331 = {};
    	adj_332 = {};
    	adj_333 = {};
    	adj_334 = {};
    	adj_335 = {};
    	adj_336 = {};
    	adj_337 = {};
    	adj_338 = {};
    	adj_339 = {};
    	adj_340 = {};
    	adj_341 = {};
        // for c in range(b + 1, 6):                                                          <L 230>
        var_320 = wp::add(var_318, var_319);
        var_322 = wp::range(var_320, var_321);
        wp::assign(var_236, var_323);
        wp::adj_assign(var_236, var_323, adj_236, adj_323);
        var_322 = wp::iter_reverse(var_322);
        start_for_42:;
            if (iter_cmp(var_322) == 0) goto end_for_42;
            var_323 = wp::iter_next(var_322);
        	adj_324 = {};
        	adj_325 = {};
        	adj_326 = {};
        	adj_327 = {};
        	adj_328 = {};
        	adj_329 = {};
        	adj_330 = {};
        	adj_331 = {};
        	adj_332 = {};
        	adj_333 = {};
        	adj_334 = {};
        	adj_335 = {};
        	adj_336 = {};
        	adj_337 = {};
        	adj_338 = {};
        	adj_339 = {};
        	adj_340 = {};
        	adj_341 = {};
            // if (violated & ((1 << a) | (1 << b) | (1 << c))) != 0:                         <L 231>
            var_325 = wp::lshift(var_324, var_313);
            var_327 = wp::lshift(var_326, var_318);
            var_328 = wp::bit_or(var_325, var_327);
            var_330 = wp::lshift(var_329, var_323);
            var_331 = wp::bit_or(var_328, var_330);
            var_332 = wp::bit_and(var_21, var_331);
            var_334 = (var_332 != var_333);
            if (var_334) {
                // res = try_active_set(s_tr, a, b, c, 3, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)       <L 232>
                var_336 = try_active_set_0(var_s_tr, var_313, var_318, var_323, var_335, var_sin_phi, var_sin_psi, var_k_mc, var_t, var_lam_over_2g, var_10);
                // if res.active > 0:                                                         <L 233>
                var_337 = &((var_336).active);
                var_340 = wp::load(var_337);
                var_339 = (var_340 > var_338);
                if (var_339) {
                    // return res                                                             <L 234>
                    goto label44;
                }
            }
            var_341 = wp::where(var_334, var_336, var_99);
            wp::assign(var_99, var_341);
            wp::adj_assign(var_99, var_341, adj_99, adj_341);
            wp::adj_where(var_334, var_336, var_99, adj_334, adj_336, adj_99, adj_341);
            if (var_334) {
                if (var_339) {
                    label44:;
                    adj_336 += adj_ret;
                    // adj: return res                                                        <L 234>
                }
                adj_336.active = adj_337;
                // adj: if res.active > 0:                                                    <L 233>
                adj_try_active_set_0(var_s_tr, var_313, var_318, var_323, var_335, var_sin_phi, var_sin_psi, var_k_mc, var_t, var_lam_over_2g, var_10, adj_s_tr, adj_313, adj_318, adj_323, adj_335, adj_sin_phi, adj_sin_psi, adj_k_mc, adj_t, adj_lam_over_2g, adj_10, adj_336);
                // adj: res = try_active_set(s_tr, a, b, c, 3, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)  <L 232>
            }
            // adj: if (violated & ((1 << a) | (1 << b) | (1 << c))) != 0:                    <L 231>
        	goto start_for_42;
        end_for_42:;
        wp::adj_add(var_318, var_319, adj_318, adj_319, adj_320);
        // adj: for c in range(b + 1, 6):                                                     <L 230>
    	goto start_for_40;
    end_for_40:;
    wp::adj_add(var_313, var_314, adj_313, adj_314, adj_315);
    // adj: for b in range(a + 1, 6):                                                         <L 229>
    var_288 = wp::iter_reverse(var_288);
    start_for_35:;
        if (iter_cmp(var_288) == 0) goto end_for_35;
        var_289 = wp::iter_next(var_288);
    	adj_290 = {};
    	adj_291 = {};
    	adj_292 = {};
    	adj_293 = {};
    	adj_294 = {};
    	adj_295 = {};
    	adj_296 = {};
    	adj_297 = {};
    	adj_298 = {};
    	adj_299 = {};
    	adj_300 = {};
    	adj_301 = {};
    	adj_302 = {};
    	adj_303 = {};
    	adj_304 = {};
    	adj_305 = {};
    	adj_306 = {};
    	adj_307 = {};
    	adj_308 = {};
    	adj_309 = {};
    	adj_310 = {};
    	adj_311 = {};
    	adj_312 = {};
        // for c in range(b + 1, 6):                                                          <L 230>
        var_291 = wp::add(var_289, var_290);
        var_293 = wp::range(var_291, var_292);
        wp::assign(var_236, var_294);
        wp::adj_assign(var_236, var_294, adj_236, adj_294);
        var_293 = wp::iter_reverse(var_293);
        start_for_37:;
            if (iter_cmp(var_293) == 0) goto end_for_37;
            var_294 = wp::iter_next(var_293);
        	adj_295 = {};
        	adj_296 = {};
        	adj_297 = {};
        	adj_298 = {};
        	adj_299 = {};
        	adj_300 = {};
        	adj_301 = {};
        	adj_302 = {};
        	adj_303 = {};
        	adj_304 = {};
        	adj_305 = {};
        	adj_306 = {};
        	adj_307 = {};
        	adj_308 = {};
        	adj_309 = {};
        	adj_310 = {};
        	adj_311 = {};
        	adj_312 = {};
            // if (violated & ((1 << a) | (1 << b) | (1 << c))) != 0:                         <L 231>
            var_296 = wp::lshift(var_295, var_284);
            var_298 = wp::lshift(var_297, var_289);
            var_299 = wp::bit_or(var_296, var_298);
            var_301 = wp::lshift(var_300, var_294);
            var_302 = wp::bit_or(var_299, var_301);
            var_303 = wp::bit_and(var_21, var_302);
            var_305 = (var_303 != var_304);
            if (var_305) {
                // res = try_active_set(s_tr, a, b, c, 3, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)       <L 232>
                var_307 = try_active_set_0(var_s_tr, var_284, var_289, var_294, var_306, var_sin_phi, var_sin_psi, var_k_mc, var_t, var_lam_over_2g, var_10);
                // if res.active > 0:                                                         <L 233>
                var_308 = &((var_307).active);
                var_311 = wp::load(var_308);
                var_310 = (var_311 > var_309);
                if (var_310) {
                    // return res                                                             <L 234>
                    goto label39;
                }
            }
            var_312 = wp::where(var_305, var_307, var_99);
            wp::assign(var_99, var_312);
            wp::adj_assign(var_99, var_312, adj_99, adj_312);
            wp::adj_where(var_305, var_307, var_99, adj_305, adj_307, adj_99, adj_312);
            if (var_305) {
                if (var_310) {
                    label39:;
                    adj_307 += adj_ret;
                    // adj: return res                                                        <L 234>
                }
                adj_307.active = adj_308;
                // adj: if res.active > 0:                                                    <L 233>
                adj_try_active_set_0(var_s_tr, var_284, var_289, var_294, var_306, var_sin_phi, var_sin_psi, var_k_mc, var_t, var_lam_over_2g, var_10, adj_s_tr, adj_284, adj_289, adj_294, adj_306, adj_sin_phi, adj_sin_psi, adj_k_mc, adj_t, adj_lam_over_2g, adj_10, adj_307);
                // adj: res = try_active_set(s_tr, a, b, c, 3, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)  <L 232>
            }
            // adj: if (violated & ((1 << a) | (1 << b) | (1 << c))) != 0:                    <L 231>
        	goto start_for_37;
        end_for_37:;
        wp::adj_add(var_289, var_290, adj_289, adj_290, adj_291);
        // adj: for c in range(b + 1, 6):                                                     <L 230>
    	goto start_for_35;
    end_for_35:;
    wp::adj_add(var_284, var_285, adj_284, adj_285, adj_286);
    // adj: for b in range(a + 1, 6):                                                         <L 229>
    var_259 = wp::iter_reverse(var_259);
    start_for_30:;
        if (iter_cmp(var_259) == 0) goto end_for_30;
        var_260 = wp::iter_next(var_259);
    	adj_261 = {};
    	adj_262 = {};
    	adj_263 = {};
    	adj_264 = {};
    	adj_265 = {};
    	adj_266 = {};
    	adj_267 = {};
    	adj_268 = {};
    	adj_269 = {};
    	adj_270 = {};
    	adj_271 = {};
    	adj_272 = {};
    	adj_273 = {};
    	adj_274 = {};
    	adj_275 = {};
    	adj_276 = {};
    	adj_277 = {};
    	adj_278 = {};
    	adj_279 = {};
    	adj_280 = {};
    	adj_281 = {};
    	adj_282 = {};
    	adj_283 = {};
        // for c in range(b + 1, 6):                                                          <L 230>
        var_262 = wp::add(var_260, var_261);
        var_264 = wp::range(var_262, var_263);
        wp::assign(var_236, var_265);
        wp::adj_assign(var_236, var_265, adj_236, adj_265);
        var_264 = wp::iter_reverse(var_264);
        start_for_32:;
            if (iter_cmp(var_264) == 0) goto end_for_32;
            var_265 = wp::iter_next(var_264);
        	adj_266 = {};
        	adj_267 = {};
        	adj_268 = {};
        	adj_269 = {};
        	adj_270 = {};
        	adj_271 = {};
        	adj_272 = {};
        	adj_273 = {};
        	adj_274 = {};
        	adj_275 = {};
        	adj_276 = {};
        	adj_277 = {};
        	adj_278 = {};
        	adj_279 = {};
        	adj_280 = {};
        	adj_281 = {};
        	adj_282 = {};
        	adj_283 = {};
            // if (violated & ((1 << a) | (1 << b) | (1 << c))) != 0:                         <L 231>
            var_267 = wp::lshift(var_266, var_255);
            var_269 = wp::lshift(var_268, var_260);
            var_270 = wp::bit_or(var_267, var_269);
            var_272 = wp::lshift(var_271, var_265);
            var_273 = wp::bit_or(var_270, var_272);
            var_274 = wp::bit_and(var_21, var_273);
            var_276 = (var_274 != var_275);
            if (var_276) {
                // res = try_active_set(s_tr, a, b, c, 3, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)       <L 232>
                var_278 = try_active_set_0(var_s_tr, var_255, var_260, var_265, var_277, var_sin_phi, var_sin_psi, var_k_mc, var_t, var_lam_over_2g, var_10);
                // if res.active > 0:                                                         <L 233>
                var_279 = &((var_278).active);
                var_282 = wp::load(var_279);
                var_281 = (var_282 > var_280);
                if (var_281) {
                    // return res                                                             <L 234>
                    goto label34;
                }
            }
            var_283 = wp::where(var_276, var_278, var_99);
            wp::assign(var_99, var_283);
            wp::adj_assign(var_99, var_283, adj_99, adj_283);
            wp::adj_where(var_276, var_278, var_99, adj_276, adj_278, adj_99, adj_283);
            if (var_276) {
                if (var_281) {
                    label34:;
                    adj_278 += adj_ret;
                    // adj: return res                                                        <L 234>
                }
                adj_278.active = adj_279;
                // adj: if res.active > 0:                                                    <L 233>
                adj_try_active_set_0(var_s_tr, var_255, var_260, var_265, var_277, var_sin_phi, var_sin_psi, var_k_mc, var_t, var_lam_over_2g, var_10, adj_s_tr, adj_255, adj_260, adj_265, adj_277, adj_sin_phi, adj_sin_psi, adj_k_mc, adj_t, adj_lam_over_2g, adj_10, adj_278);
                // adj: res = try_active_set(s_tr, a, b, c, 3, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)  <L 232>
            }
            // adj: if (violated & ((1 << a) | (1 << b) | (1 << c))) != 0:                    <L 231>
        	goto start_for_32;
        end_for_32:;
        wp::adj_add(var_260, var_261, adj_260, adj_261, adj_262);
        // adj: for c in range(b + 1, 6):                                                     <L 230>
    	goto start_for_30;
    end_for_30:;
    wp::adj_add(var_255, var_256, adj_255, adj_256, adj_257);
    // adj: for b in range(a + 1, 6):                                                         <L 229>
    var_230 = wp::iter_reverse(var_230);
    start_for_25:;
        if (iter_cmp(var_230) == 0) goto end_for_25;
        var_231 = wp::iter_next(var_230);
    	adj_232 = {};
    	adj_233 = {};
    	adj_234 = {};
    	adj_235 = {};
    	adj_236 = {};
    	adj_237 = {};
    	adj_238 = {};
    	adj_239 = {};
    	adj_240 = {};
    	adj_241 = {};
    	adj_242 = {};
    	adj_243 = {};
    	adj_244 = {};
    	adj_245 = {};
    	adj_246 = {};
    	adj_247 = {};
    	adj_248 = {};
    	adj_249 = {};
    	adj_250 = {};
    	adj_251 = {};
    	adj_252 = {};
    	adj_253 = {};
    	adj_254 = {};
        // for c in range(b + 1, 6):                                                          <L 230>
        var_233 = wp::add(var_231, var_232);
        var_235 = wp::range(var_233, var_234);
        var_235 = wp::iter_reverse(var_235);
        start_for_27:;
            if (iter_cmp(var_235) == 0) goto end_for_27;
            var_236 = wp::iter_next(var_235);
        	adj_237 = {};
        	adj_238 = {};
        	adj_239 = {};
        	adj_240 = {};
        	adj_241 = {};
        	adj_242 = {};
        	adj_243 = {};
        	adj_244 = {};
        	adj_245 = {};
        	adj_246 = {};
        	adj_247 = {};
        	adj_248 = {};
        	adj_249 = {};
        	adj_250 = {};
        	adj_251 = {};
        	adj_252 = {};
        	adj_253 = {};
        	adj_254 = {};
            // if (violated & ((1 << a) | (1 << b) | (1 << c))) != 0:                         <L 231>
            var_238 = wp::lshift(var_237, var_226);
            var_240 = wp::lshift(var_239, var_231);
            var_241 = wp::bit_or(var_238, var_240);
            var_243 = wp::lshift(var_242, var_236);
            var_244 = wp::bit_or(var_241, var_243);
            var_245 = wp::bit_and(var_21, var_244);
            var_247 = (var_245 != var_246);
            if (var_247) {
                // res = try_active_set(s_tr, a, b, c, 3, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)       <L 232>
                var_249 = try_active_set_0(var_s_tr, var_226, var_231, var_236, var_248, var_sin_phi, var_sin_psi, var_k_mc, var_t, var_lam_over_2g, var_10);
                // if res.active > 0:                                                         <L 233>
                var_250 = &((var_249).active);
                var_253 = wp::load(var_250);
                var_252 = (var_253 > var_251);
                if (var_252) {
                    // return res                                                             <L 234>
                    goto label29;
                }
            }
            var_254 = wp::where(var_247, var_249, var_99);
            wp::assign(var_99, var_254);
            wp::adj_assign(var_99, var_254, adj_99, adj_254);
            wp::adj_where(var_247, var_249, var_99, adj_247, adj_249, adj_99, adj_254);
            if (var_247) {
                if (var_252) {
                    label29:;
                    adj_249 += adj_ret;
                    // adj: return res                                                        <L 234>
                }
                adj_249.active = adj_250;
                // adj: if res.active > 0:                                                    <L 233>
                adj_try_active_set_0(var_s_tr, var_226, var_231, var_236, var_248, var_sin_phi, var_sin_psi, var_k_mc, var_t, var_lam_over_2g, var_10, adj_s_tr, adj_226, adj_231, adj_236, adj_248, adj_sin_phi, adj_sin_psi, adj_k_mc, adj_t, adj_lam_over_2g, adj_10, adj_249);
                // adj: res = try_active_set(s_tr, a, b, c, 3, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)  <L 232>
            }
            // adj: if (violated & ((1 << a) | (1 << b) | (1 << c))) != 0:                    <L 231>
        	goto start_for_27;
        end_for_27:;
        wp::adj_add(var_231, var_232, adj_231, adj_232, adj_233);
        // adj: for c in range(b + 1, 6):                                                     <L 230>
    	goto start_for_25;
    end_for_25:;
    wp::adj_add(var_226, var_227, adj_226, adj_227, adj_228);
    // adj: for b in range(a + 1, 6):                                                         <L 229>
    // adj: for a in range(6):                                                                <L 228>
    var_209 = wp::iter_reverse(var_209);
    start_for_22:;
        if (iter_cmp(var_209) == 0) goto end_for_22;
        var_210 = wp::iter_next(var_209);
    	adj_211 = {};
    	adj_212 = {};
    	adj_213 = {};
    	adj_214 = {};
    	adj_215 = {};
    	adj_216 = {};
    	adj_217 = {};
    	adj_218 = {};
    	adj_219 = {};
    	adj_220 = {};
    	adj_221 = {};
    	adj_222 = {};
    	adj_223 = {};
    	adj_224 = {};
    	adj_225 = {};
        // if (violated & ((1 << a) | (1 << b))) != 0:                                        <L 224>
        var_212 = wp::lshift(var_211, var_205);
        var_214 = wp::lshift(var_213, var_210);
        var_215 = wp::bit_or(var_212, var_214);
        var_216 = wp::bit_and(var_21, var_215);
        var_218 = (var_216 != var_217);
        if (var_218) {
            // res = try_active_set(s_tr, a, b, b, 2, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)       <L 225>
            var_220 = try_active_set_0(var_s_tr, var_205, var_210, var_210, var_219, var_sin_phi, var_sin_psi, var_k_mc, var_t, var_lam_over_2g, var_10);
            // if res.active > 0:                                                             <L 226>
            var_221 = &((var_220).active);
            var_224 = wp::load(var_221);
            var_223 = (var_224 > var_222);
            if (var_223) {
                // return res                                                                 <L 227>
                goto label24;
            }
        }
        var_225 = wp::where(var_218, var_220, var_99);
        wp::assign(var_99, var_225);
        wp::adj_assign(var_99, var_225, adj_99, adj_225);
        wp::adj_where(var_218, var_220, var_99, adj_218, adj_220, adj_99, adj_225);
        if (var_218) {
            if (var_223) {
                label24:;
                adj_220 += adj_ret;
                // adj: return res                                                            <L 227>
            }
            adj_220.active = adj_221;
            // adj: if res.active > 0:                                                        <L 226>
            adj_try_active_set_0(var_s_tr, var_205, var_210, var_210, var_219, var_sin_phi, var_sin_psi, var_k_mc, var_t, var_lam_over_2g, var_10, adj_s_tr, adj_205, adj_210, adj_210, adj_219, adj_sin_phi, adj_sin_psi, adj_k_mc, adj_t, adj_lam_over_2g, adj_10, adj_220);
            // adj: res = try_active_set(s_tr, a, b, b, 2, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)  <L 225>
        }
        // adj: if (violated & ((1 << a) | (1 << b))) != 0:                                   <L 224>
    	goto start_for_22;
    end_for_22:;
    wp::adj_add(var_205, var_206, adj_205, adj_206, adj_207);
    // adj: for b in range(a + 1, 6):                                                         <L 223>
    var_188 = wp::iter_reverse(var_188);
    start_for_19:;
        if (iter_cmp(var_188) == 0) goto end_for_19;
        var_189 = wp::iter_next(var_188);
    	adj_190 = {};
    	adj_191 = {};
    	adj_192 = {};
    	adj_193 = {};
    	adj_194 = {};
    	adj_195 = {};
    	adj_196 = {};
    	adj_197 = {};
    	adj_198 = {};
    	adj_199 = {};
    	adj_200 = {};
    	adj_201 = {};
    	adj_202 = {};
    	adj_203 = {};
    	adj_204 = {};
        // if (violated & ((1 << a) | (1 << b))) != 0:                                        <L 224>
        var_191 = wp::lshift(var_190, var_184);
        var_193 = wp::lshift(var_192, var_189);
        var_194 = wp::bit_or(var_191, var_193);
        var_195 = wp::bit_and(var_21, var_194);
        var_197 = (var_195 != var_196);
        if (var_197) {
            // res = try_active_set(s_tr, a, b, b, 2, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)       <L 225>
            var_199 = try_active_set_0(var_s_tr, var_184, var_189, var_189, var_198, var_sin_phi, var_sin_psi, var_k_mc, var_t, var_lam_over_2g, var_10);
            // if res.active > 0:                                                             <L 226>
            var_200 = &((var_199).active);
            var_203 = wp::load(var_200);
            var_202 = (var_203 > var_201);
            if (var_202) {
                // return res                                                                 <L 227>
                goto label21;
            }
        }
        var_204 = wp::where(var_197, var_199, var_99);
        wp::assign(var_99, var_204);
        wp::adj_assign(var_99, var_204, adj_99, adj_204);
        wp::adj_where(var_197, var_199, var_99, adj_197, adj_199, adj_99, adj_204);
        if (var_197) {
            if (var_202) {
                label21:;
                adj_199 += adj_ret;
                // adj: return res                                                            <L 227>
            }
            adj_199.active = adj_200;
            // adj: if res.active > 0:                                                        <L 226>
            adj_try_active_set_0(var_s_tr, var_184, var_189, var_189, var_198, var_sin_phi, var_sin_psi, var_k_mc, var_t, var_lam_over_2g, var_10, adj_s_tr, adj_184, adj_189, adj_189, adj_198, adj_sin_phi, adj_sin_psi, adj_k_mc, adj_t, adj_lam_over_2g, adj_10, adj_199);
            // adj: res = try_active_set(s_tr, a, b, b, 2, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)  <L 225>
        }
        // adj: if (violated & ((1 << a) | (1 << b))) != 0:                                   <L 224>
    	goto start_for_19;
    end_for_19:;
    wp::adj_add(var_184, var_185, adj_184, adj_185, adj_186);
    // adj: for b in range(a + 1, 6):                                                         <L 223>
    var_167 = wp::iter_reverse(var_167);
    start_for_16:;
        if (iter_cmp(var_167) == 0) goto end_for_16;
        var_168 = wp::iter_next(var_167);
    	adj_169 = {};
    	adj_170 = {};
    	adj_171 = {};
    	adj_172 = {};
    	adj_173 = {};
    	adj_174 = {};
    	adj_175 = {};
    	adj_176 = {};
    	adj_177 = {};
    	adj_178 = {};
    	adj_179 = {};
    	adj_180 = {};
    	adj_181 = {};
    	adj_182 = {};
    	adj_183 = {};
        // if (violated & ((1 << a) | (1 << b))) != 0:                                        <L 224>
        var_170 = wp::lshift(var_169, var_163);
        var_172 = wp::lshift(var_171, var_168);
        var_173 = wp::bit_or(var_170, var_172);
        var_174 = wp::bit_and(var_21, var_173);
        var_176 = (var_174 != var_175);
        if (var_176) {
            // res = try_active_set(s_tr, a, b, b, 2, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)       <L 225>
            var_178 = try_active_set_0(var_s_tr, var_163, var_168, var_168, var_177, var_sin_phi, var_sin_psi, var_k_mc, var_t, var_lam_over_2g, var_10);
            // if res.active > 0:                                                             <L 226>
            var_179 = &((var_178).active);
            var_182 = wp::load(var_179);
            var_181 = (var_182 > var_180);
            if (var_181) {
                // return res                                                                 <L 227>
                goto label18;
            }
        }
        var_183 = wp::where(var_176, var_178, var_99);
        wp::assign(var_99, var_183);
        wp::adj_assign(var_99, var_183, adj_99, adj_183);
        wp::adj_where(var_176, var_178, var_99, adj_176, adj_178, adj_99, adj_183);
        if (var_176) {
            if (var_181) {
                label18:;
                adj_178 += adj_ret;
                // adj: return res                                                            <L 227>
            }
            adj_178.active = adj_179;
            // adj: if res.active > 0:                                                        <L 226>
            adj_try_active_set_0(var_s_tr, var_163, var_168, var_168, var_177, var_sin_phi, var_sin_psi, var_k_mc, var_t, var_lam_over_2g, var_10, adj_s_tr, adj_163, adj_168, adj_168, adj_177, adj_sin_phi, adj_sin_psi, adj_k_mc, adj_t, adj_lam_over_2g, adj_10, adj_178);
            // adj: res = try_active_set(s_tr, a, b, b, 2, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)  <L 225>
        }
        // adj: if (violated & ((1 << a) | (1 << b))) != 0:                                   <L 224>
    	goto start_for_16;
    end_for_16:;
    wp::adj_add(var_163, var_164, adj_163, adj_164, adj_165);
    // adj: for b in range(a + 1, 6):                                                         <L 223>
    var_146 = wp::iter_reverse(var_146);
    start_for_13:;
        if (iter_cmp(var_146) == 0) goto end_for_13;
        var_147 = wp::iter_next(var_146);
    	adj_148 = {};
    	adj_149 = {};
    	adj_150 = {};
    	adj_151 = {};
    	adj_152 = {};
    	adj_153 = {};
    	adj_154 = {};
    	adj_155 = {};
    	adj_156 = {};
    	adj_157 = {};
    	adj_158 = {};
    	adj_159 = {};
    	adj_160 = {};
    	adj_161 = {};
    	adj_162 = {};
        // if (violated & ((1 << a) | (1 << b))) != 0:                                        <L 224>
        var_149 = wp::lshift(var_148, var_142);
        var_151 = wp::lshift(var_150, var_147);
        var_152 = wp::bit_or(var_149, var_151);
        var_153 = wp::bit_and(var_21, var_152);
        var_155 = (var_153 != var_154);
        if (var_155) {
            // res = try_active_set(s_tr, a, b, b, 2, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)       <L 225>
            var_157 = try_active_set_0(var_s_tr, var_142, var_147, var_147, var_156, var_sin_phi, var_sin_psi, var_k_mc, var_t, var_lam_over_2g, var_10);
            // if res.active > 0:                                                             <L 226>
            var_158 = &((var_157).active);
            var_161 = wp::load(var_158);
            var_160 = (var_161 > var_159);
            if (var_160) {
                // return res                                                                 <L 227>
                goto label15;
            }
        }
        var_162 = wp::where(var_155, var_157, var_99);
        wp::assign(var_99, var_162);
        wp::adj_assign(var_99, var_162, adj_99, adj_162);
        wp::adj_where(var_155, var_157, var_99, adj_155, adj_157, adj_99, adj_162);
        if (var_155) {
            if (var_160) {
                label15:;
                adj_157 += adj_ret;
                // adj: return res                                                            <L 227>
            }
            adj_157.active = adj_158;
            // adj: if res.active > 0:                                                        <L 226>
            adj_try_active_set_0(var_s_tr, var_142, var_147, var_147, var_156, var_sin_phi, var_sin_psi, var_k_mc, var_t, var_lam_over_2g, var_10, adj_s_tr, adj_142, adj_147, adj_147, adj_156, adj_sin_phi, adj_sin_psi, adj_k_mc, adj_t, adj_lam_over_2g, adj_10, adj_157);
            // adj: res = try_active_set(s_tr, a, b, b, 2, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)  <L 225>
        }
        // adj: if (violated & ((1 << a) | (1 << b))) != 0:                                   <L 224>
    	goto start_for_13;
    end_for_13:;
    wp::adj_add(var_142, var_143, adj_142, adj_143, adj_144);
    // adj: for b in range(a + 1, 6):                                                         <L 223>
    var_125 = wp::iter_reverse(var_125);
    start_for_10:;
        if (iter_cmp(var_125) == 0) goto end_for_10;
        var_126 = wp::iter_next(var_125);
    	adj_127 = {};
    	adj_128 = {};
    	adj_129 = {};
    	adj_130 = {};
    	adj_131 = {};
    	adj_132 = {};
    	adj_133 = {};
    	adj_134 = {};
    	adj_135 = {};
    	adj_136 = {};
    	adj_137 = {};
    	adj_138 = {};
    	adj_139 = {};
    	adj_140 = {};
    	adj_141 = {};
        // if (violated & ((1 << a) | (1 << b))) != 0:                                        <L 224>
        var_128 = wp::lshift(var_127, var_121);
        var_130 = wp::lshift(var_129, var_126);
        var_131 = wp::bit_or(var_128, var_130);
        var_132 = wp::bit_and(var_21, var_131);
        var_134 = (var_132 != var_133);
        if (var_134) {
            // res = try_active_set(s_tr, a, b, b, 2, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)       <L 225>
            var_136 = try_active_set_0(var_s_tr, var_121, var_126, var_126, var_135, var_sin_phi, var_sin_psi, var_k_mc, var_t, var_lam_over_2g, var_10);
            // if res.active > 0:                                                             <L 226>
            var_137 = &((var_136).active);
            var_140 = wp::load(var_137);
            var_139 = (var_140 > var_138);
            if (var_139) {
                // return res                                                                 <L 227>
                goto label12;
            }
        }
        var_141 = wp::where(var_134, var_136, var_99);
        wp::assign(var_99, var_141);
        wp::adj_assign(var_99, var_141, adj_99, adj_141);
        wp::adj_where(var_134, var_136, var_99, adj_134, adj_136, adj_99, adj_141);
        if (var_134) {
            if (var_139) {
                label12:;
                adj_136 += adj_ret;
                // adj: return res                                                            <L 227>
            }
            adj_136.active = adj_137;
            // adj: if res.active > 0:                                                        <L 226>
            adj_try_active_set_0(var_s_tr, var_121, var_126, var_126, var_135, var_sin_phi, var_sin_psi, var_k_mc, var_t, var_lam_over_2g, var_10, adj_s_tr, adj_121, adj_126, adj_126, adj_135, adj_sin_phi, adj_sin_psi, adj_k_mc, adj_t, adj_lam_over_2g, adj_10, adj_136);
            // adj: res = try_active_set(s_tr, a, b, b, 2, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)  <L 225>
        }
        // adj: if (violated & ((1 << a) | (1 << b))) != 0:                                   <L 224>
    	goto start_for_10;
    end_for_10:;
    wp::adj_add(var_121, var_122, adj_121, adj_122, adj_123);
    // adj: for b in range(a + 1, 6):                                                         <L 223>
    var_104 = wp::iter_reverse(var_104);
    start_for_7:;
        if (iter_cmp(var_104) == 0) goto end_for_7;
        var_105 = wp::iter_next(var_104);
    	adj_106 = {};
    	adj_107 = {};
    	adj_108 = {};
    	adj_109 = {};
    	adj_110 = {};
    	adj_111 = {};
    	adj_112 = {};
    	adj_113 = {};
    	adj_114 = {};
    	adj_115 = {};
    	adj_116 = {};
    	adj_117 = {};
    	adj_118 = {};
    	adj_119 = {};
    	adj_120 = {};
        // if (violated & ((1 << a) | (1 << b))) != 0:                                        <L 224>
        var_107 = wp::lshift(var_106, var_100);
        var_109 = wp::lshift(var_108, var_105);
        var_110 = wp::bit_or(var_107, var_109);
        var_111 = wp::bit_and(var_21, var_110);
        var_113 = (var_111 != var_112);
        if (var_113) {
            // res = try_active_set(s_tr, a, b, b, 2, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)       <L 225>
            var_115 = try_active_set_0(var_s_tr, var_100, var_105, var_105, var_114, var_sin_phi, var_sin_psi, var_k_mc, var_t, var_lam_over_2g, var_10);
            // if res.active > 0:                                                             <L 226>
            var_116 = &((var_115).active);
            var_119 = wp::load(var_116);
            var_118 = (var_119 > var_117);
            if (var_118) {
                // return res                                                                 <L 227>
                goto label9;
            }
        }
        var_120 = wp::where(var_113, var_115, var_99);
        wp::assign(var_99, var_120);
        wp::adj_assign(var_99, var_120, adj_99, adj_120);
        wp::adj_where(var_113, var_115, var_99, adj_113, adj_115, adj_99, adj_120);
        if (var_113) {
            if (var_118) {
                label9:;
                adj_115 += adj_ret;
                // adj: return res                                                            <L 227>
            }
            adj_115.active = adj_116;
            // adj: if res.active > 0:                                                        <L 226>
            adj_try_active_set_0(var_s_tr, var_100, var_105, var_105, var_114, var_sin_phi, var_sin_psi, var_k_mc, var_t, var_lam_over_2g, var_10, adj_s_tr, adj_100, adj_105, adj_105, adj_114, adj_sin_phi, adj_sin_psi, adj_k_mc, adj_t, adj_lam_over_2g, adj_10, adj_115);
            // adj: res = try_active_set(s_tr, a, b, b, 2, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)  <L 225>
        }
        // adj: if (violated & ((1 << a) | (1 << b))) != 0:                                   <L 224>
    	goto start_for_7;
    end_for_7:;
    wp::adj_add(var_100, var_101, adj_100, adj_101, adj_102);
    // adj: for b in range(a + 1, 6):                                                         <L 223>
    // adj: for a in range(6):                                                                <L 222>
    wp::adj_where(var_92, var_94, var_86, adj_92, adj_94, adj_86, adj_99);
    if (var_92) {
        if (var_97) {
            label6:;
            adj_94 += adj_ret;
            // adj: return res                                                                <L 221>
        }
        adj_94.active = adj_95;
        // adj: if res.active > 0:                                                            <L 220>
        adj_try_active_set_0(var_s_tr, var_87, var_87, var_87, var_93, var_sin_phi, var_sin_psi, var_k_mc, var_t, var_lam_over_2g, var_10, adj_s_tr, adj_87, adj_87, adj_87, adj_93, adj_sin_phi, adj_sin_psi, adj_k_mc, adj_t, adj_lam_over_2g, adj_10, adj_94);
        // adj: res = try_active_set(s_tr, a, a, a, 1, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)  <L 219>
    }
    // adj: if (violated >> a) & 1 == 1:                                                      <L 218>
    wp::adj_where(var_79, var_81, var_73, adj_79, adj_81, adj_73, adj_86);
    if (var_79) {
        if (var_84) {
            label5:;
            adj_81 += adj_ret;
            // adj: return res                                                                <L 221>
        }
        adj_81.active = adj_82;
        // adj: if res.active > 0:                                                            <L 220>
        adj_try_active_set_0(var_s_tr, var_74, var_74, var_74, var_80, var_sin_phi, var_sin_psi, var_k_mc, var_t, var_lam_over_2g, var_10, adj_s_tr, adj_74, adj_74, adj_74, adj_80, adj_sin_phi, adj_sin_psi, adj_k_mc, adj_t, adj_lam_over_2g, adj_10, adj_81);
        // adj: res = try_active_set(s_tr, a, a, a, 1, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)  <L 219>
    }
    // adj: if (violated >> a) & 1 == 1:                                                      <L 218>
    wp::adj_where(var_66, var_68, var_60, adj_66, adj_68, adj_60, adj_73);
    if (var_66) {
        if (var_71) {
            label4:;
            adj_68 += adj_ret;
            // adj: return res                                                                <L 221>
        }
        adj_68.active = adj_69;
        // adj: if res.active > 0:                                                            <L 220>
        adj_try_active_set_0(var_s_tr, var_61, var_61, var_61, var_67, var_sin_phi, var_sin_psi, var_k_mc, var_t, var_lam_over_2g, var_10, adj_s_tr, adj_61, adj_61, adj_61, adj_67, adj_sin_phi, adj_sin_psi, adj_k_mc, adj_t, adj_lam_over_2g, adj_10, adj_68);
        // adj: res = try_active_set(s_tr, a, a, a, 1, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)  <L 219>
    }
    // adj: if (violated >> a) & 1 == 1:                                                      <L 218>
    wp::adj_where(var_53, var_55, var_47, adj_53, adj_55, adj_47, adj_60);
    if (var_53) {
        if (var_58) {
            label3:;
            adj_55 += adj_ret;
            // adj: return res                                                                <L 221>
        }
        adj_55.active = adj_56;
        // adj: if res.active > 0:                                                            <L 220>
        adj_try_active_set_0(var_s_tr, var_48, var_48, var_48, var_54, var_sin_phi, var_sin_psi, var_k_mc, var_t, var_lam_over_2g, var_10, adj_s_tr, adj_48, adj_48, adj_48, adj_54, adj_sin_phi, adj_sin_psi, adj_k_mc, adj_t, adj_lam_over_2g, adj_10, adj_55);
        // adj: res = try_active_set(s_tr, a, a, a, 1, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)  <L 219>
    }
    // adj: if (violated >> a) & 1 == 1:                                                      <L 218>
    wp::adj_where(var_40, var_42, var_34, adj_40, adj_42, adj_34, adj_47);
    if (var_40) {
        if (var_45) {
            label2:;
            adj_42 += adj_ret;
            // adj: return res                                                                <L 221>
        }
        adj_42.active = adj_43;
        // adj: if res.active > 0:                                                            <L 220>
        adj_try_active_set_0(var_s_tr, var_35, var_35, var_35, var_41, var_sin_phi, var_sin_psi, var_k_mc, var_t, var_lam_over_2g, var_10, adj_s_tr, adj_35, adj_35, adj_35, adj_41, adj_sin_phi, adj_sin_psi, adj_k_mc, adj_t, adj_lam_over_2g, adj_10, adj_42);
        // adj: res = try_active_set(s_tr, a, a, a, 1, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)  <L 219>
    }
    // adj: if (violated >> a) & 1 == 1:                                                      <L 218>
    wp::adj_where(var_27, var_29, var_11, adj_27, adj_29, adj_11, adj_34);
    if (var_27) {
        if (var_32) {
            label1:;
            adj_29 += adj_ret;
            // adj: return res                                                                <L 221>
        }
        adj_29.active = adj_30;
        // adj: if res.active > 0:                                                            <L 220>
        adj_try_active_set_0(var_s_tr, var_22, var_22, var_22, var_28, var_sin_phi, var_sin_psi, var_k_mc, var_t, var_lam_over_2g, var_10, adj_s_tr, adj_22, adj_22, adj_22, adj_28, adj_sin_phi, adj_sin_psi, adj_k_mc, adj_t, adj_lam_over_2g, adj_10, adj_29);
        // adj: res = try_active_set(s_tr, a, a, a, 1, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)  <L 219>
    }
    // adj: if (violated >> a) & 1 == 1:                                                      <L 218>
    // adj: for a in range(6):                                                                <L 217>
    adj_violated_planes_0(var_s_tr, var_sin_phi, var_k_mc, var_t, adj_s_tr, adj_sin_phi, adj_k_mc, adj_t, adj_21);
    // adj: violated = violated_planes(s_tr, sin_phi, k_mc, t)                                <L 216>
    if (var_20) {
        label0:;
        adj_11 += adj_ret;
        // adj: return res                                                                    <L 215>
    }
    wp::adj_mul(var_18, var_10, adj_18, adj_10, adj_19);
    adj_yield_value_0(var_s_tr, var_sin_phi, var_k_mc, var_t, adj_s_tr, adj_sin_phi, adj_k_mc, adj_t, adj_17);
    // adj: if yield_value(s_tr, sin_phi, k_mc, t) <= wp.float64(YIELD_TOL) * scale:          <L 214>
    adj_11.active = {};
    // adj: res.active = ELASTIC                                                              <L 213>
    adj_15 += adj_11.dlam;
    adj_11.dlam = {};
    wp::adj_vec_t(var_12, var_13, var_14, adj_12, adj_13, adj_14, adj_15);
    // adj: res.dlam = wp.vec3d(wp.float64(0.0), wp.float64(0.0), wp.float64(0.0))            <L 212>
    adj_s_tr += adj_11.stress;
    adj_11.stress = {};
    // adj: res.stress = s_tr                                                                 <L 211>
    // adj: res = ReturnResult()                                                              <L 210>
    wp::adj_max(var_7, var_9, adj_7, adj_9, adj_10);
    wp::adj_max(var_8, var_0, adj_8, adj_0, adj_9);
    wp::adj_max(var_k_mc, var_t, adj_k_mc, adj_t, adj_8);
    wp::adj_max(var_3, var_6, adj_3, adj_6, adj_7);
    wp::adj_abs(var_5, adj_5, adj_6);
    wp::adj_extract(var_s_tr, var_4, adj_s_tr, adj_4, adj_5);
    wp::adj_abs(var_2, adj_2, adj_3);
    wp::adj_extract(var_s_tr, var_1, adj_s_tr, adj_1, adj_2);
    // adj: scale = wp.max(wp.max(wp.abs(s_tr[0]), wp.abs(s_tr[2])), wp.max(wp.max(k_mc, t), one))  <L 209>
    // adj: one = wp.float64(1.0)                                                             <L 208>
    // adj: def mohr_coulomb_return(                                                          <L 192>
    return;
}


// /work/main/src/matgns/mpm/return_mapping.py:243
static void adj_plane_strain_return_0(
    wp::vec_t<4, wp::float32> var_sig,
    wp::float32 var_sin_phi,
    wp::float32 var_sin_psi,
    wp::float32 var_k_mc,
    wp::float32 var_t,
    wp::float32 var_lam_over_2g,
    wp::vec_t<4, wp::float32> & adj_sig,
    wp::float32 & adj_sin_phi,
    wp::float32 & adj_sin_psi,
    wp::float32 & adj_k_mc,
    wp::float32 & adj_t,
    wp::float32 & adj_lam_over_2g,
    wp::vec_t<4, wp::float32> & adj_ret)
{
    //---------
    // primal vars
    const wp::float32 var_0 = 0.5;
    const wp::int32 var_1 = 0;
    wp::float32 var_2;
    const wp::int32 var_3 = 1;
    wp::float32 var_4;
    wp::float32 var_5;
    wp::float32 var_6;
    const wp::float32 var_7 = 0.5;
    const wp::int32 var_8 = 0;
    wp::float32 var_9;
    const wp::int32 var_10 = 1;
    wp::float32 var_11;
    wp::float32 var_12;
    wp::float32 var_13;
    wp::float32 var_14;
    const wp::int32 var_15 = 2;
    wp::float32 var_16;
    const wp::int32 var_17 = 2;
    wp::float32 var_18;
    wp::float32 var_19;
    wp::float32 var_20;
    wp::float32 var_21;
    const wp::float32 var_22 = 1.0;
    const wp::float32 var_23 = 0.0;
    const wp::float32 var_24 = 0.0;
    bool var_25;
    wp::float32 var_26;
    const wp::int32 var_27 = 2;
    wp::float32 var_28;
    wp::float32 var_29;
    wp::float32 var_30;
    wp::float32 var_31;
    wp::float32 var_32;
    wp::float32 var_33;
    const wp::int32 var_34 = 3;
    wp::float32 var_35;
    wp::float64 var_36;
    wp::float64 var_37;
    wp::float64 var_38;
    wp::vec_t<3, wp::float64> var_39;
    const wp::int32 var_40 = 2;
    bool var_41;
    wp::vec_t<3, wp::float64> var_42;
    const wp::int32 var_43 = 0;
    bool var_44;
    wp::vec_t<3, wp::float64> var_45;
    const wp::int32 var_46 = 1;
    wp::vec_t<3, wp::float64> var_47;
    wp::int32 var_48;
    wp::vec_t<3, wp::float64> var_49;
    wp::int32 var_50;
    wp::float64 var_51;
    wp::float64 var_52;
    wp::float64 var_53;
    wp::float64 var_54;
    wp::float64 var_55;
    ReturnResult_9c597d10 var_56;
    wp::int32* var_57;
    const wp::int32 var_58 = 0;
    bool var_59;
    wp::int32 var_60;
    wp::vec_t<3, wp::float64>* var_61;
    wp::vec_t<3, wp::float64> var_62;
    wp::vec_t<3, wp::float64> var_63;
    const wp::int32 var_64 = 0;
    wp::float64 var_65;
    wp::float32 var_66;
    const wp::int32 var_67 = 1;
    wp::float64 var_68;
    wp::float32 var_69;
    const wp::int32 var_70 = 2;
    wp::float64 var_71;
    wp::float32 var_72;
    const wp::int32 var_73 = 0;
    bool var_74;
    const wp::int32 var_75 = 0;
    wp::float64 var_76;
    wp::float32 var_77;
    const wp::int32 var_78 = 1;
    wp::float64 var_79;
    wp::float32 var_80;
    const wp::int32 var_81 = 2;
    wp::float64 var_82;
    wp::float32 var_83;
    const wp::int32 var_84 = 1;
    bool var_85;
    const wp::int32 var_86 = 0;
    wp::float64 var_87;
    wp::float32 var_88;
    const wp::int32 var_89 = 1;
    wp::float64 var_90;
    wp::float32 var_91;
    const wp::int32 var_92 = 2;
    wp::float64 var_93;
    wp::float32 var_94;
    wp::float32 var_95;
    wp::float32 var_96;
    wp::float32 var_97;
    wp::float32 var_98;
    wp::float32 var_99;
    wp::float32 var_100;
    const wp::float32 var_101 = 0.5;
    wp::float32 var_102;
    wp::float32 var_103;
    const wp::float32 var_104 = 0.5;
    wp::float32 var_105;
    wp::float32 var_106;
    wp::float32 var_107;
    wp::float32 var_108;
    wp::float32 var_109;
    wp::float32 var_110;
    wp::float32 var_111;
    wp::vec_t<4, wp::float32> var_112;
    //---------
    // dual vars
    wp::float32 adj_0 = {};
    wp::int32 adj_1 = {};
    wp::float32 adj_2 = {};
    wp::int32 adj_3 = {};
    wp::float32 adj_4 = {};
    wp::float32 adj_5 = {};
    wp::float32 adj_6 = {};
    wp::float32 adj_7 = {};
    wp::int32 adj_8 = {};
    wp::float32 adj_9 = {};
    wp::int32 adj_10 = {};
    wp::float32 adj_11 = {};
    wp::float32 adj_12 = {};
    wp::float32 adj_13 = {};
    wp::float32 adj_14 = {};
    wp::int32 adj_15 = {};
    wp::float32 adj_16 = {};
    wp::int32 adj_17 = {};
    wp::float32 adj_18 = {};
    wp::float32 adj_19 = {};
    wp::float32 adj_20 = {};
    wp::float32 adj_21 = {};
    wp::float32 adj_22 = {};
    wp::float32 adj_23 = {};
    wp::float32 adj_24 = {};
    bool adj_25 = {};
    wp::float32 adj_26 = {};
    wp::int32 adj_27 = {};
    wp::float32 adj_28 = {};
    wp::float32 adj_29 = {};
    wp::float32 adj_30 = {};
    wp::float32 adj_31 = {};
    wp::float32 adj_32 = {};
    wp::float32 adj_33 = {};
    wp::int32 adj_34 = {};
    wp::float32 adj_35 = {};
    wp::float64 adj_36 = {};
    wp::float64 adj_37 = {};
    wp::float64 adj_38 = {};
    wp::vec_t<3, wp::float64> adj_39 = {};
    wp::int32 adj_40 = {};
    bool adj_41 = {};
    wp::vec_t<3, wp::float64> adj_42 = {};
    wp::int32 adj_43 = {};
    bool adj_44 = {};
    wp::vec_t<3, wp::float64> adj_45 = {};
    wp::int32 adj_46 = {};
    wp::vec_t<3, wp::float64> adj_47 = {};
    wp::int32 adj_48 = {};
    wp::vec_t<3, wp::float64> adj_49 = {};
    wp::int32 adj_50 = {};
    wp::float64 adj_51 = {};
    wp::float64 adj_52 = {};
    wp::float64 adj_53 = {};
    wp::float64 adj_54 = {};
    wp::float64 adj_55 = {};
    ReturnResult_9c597d10 adj_56 = {};
    wp::int32 adj_57 = {};
    wp::int32 adj_58 = {};
    bool adj_59 = {};
    wp::int32 adj_60 = {};
    wp::vec_t<3, wp::float64> adj_61 = {};
    wp::vec_t<3, wp::float64> adj_62 = {};
    wp::vec_t<3, wp::float64> adj_63 = {};
    wp::int32 adj_64 = {};
    wp::float64 adj_65 = {};
    wp::float32 adj_66 = {};
    wp::int32 adj_67 = {};
    wp::float64 adj_68 = {};
    wp::float32 adj_69 = {};
    wp::int32 adj_70 = {};
    wp::float64 adj_71 = {};
    wp::float32 adj_72 = {};
    wp::int32 adj_73 = {};
    bool adj_74 = {};
    wp::int32 adj_75 = {};
    wp::float64 adj_76 = {};
    wp::float32 adj_77 = {};
    wp::int32 adj_78 = {};
    wp::float64 adj_79 = {};
    wp::float32 adj_80 = {};
    wp::int32 adj_81 = {};
    wp::float64 adj_82 = {};
    wp::float32 adj_83 = {};
    wp::int32 adj_84 = {};
    bool adj_85 = {};
    wp::int32 adj_86 = {};
    wp::float64 adj_87 = {};
    wp::float32 adj_88 = {};
    wp::int32 adj_89 = {};
    wp::float64 adj_90 = {};
    wp::float32 adj_91 = {};
    wp::int32 adj_92 = {};
    wp::float64 adj_93 = {};
    wp::float32 adj_94 = {};
    wp::float32 adj_95 = {};
    wp::float32 adj_96 = {};
    wp::float32 adj_97 = {};
    wp::float32 adj_98 = {};
    wp::float32 adj_99 = {};
    wp::float32 adj_100 = {};
    wp::float32 adj_101 = {};
    wp::float32 adj_102 = {};
    wp::float32 adj_103 = {};
    wp::float32 adj_104 = {};
    wp::float32 adj_105 = {};
    wp::float32 adj_106 = {};
    wp::float32 adj_107 = {};
    wp::float32 adj_108 = {};
    wp::float32 adj_109 = {};
    wp::float32 adj_110 = {};
    wp::float32 adj_111 = {};
    wp::vec_t<4, wp::float32> adj_112 = {};
    //---------
    // forward
    // def plane_strain_return(                                                               <L 244>
    // mean = 0.5 * (sig[0] + sig[1])                                                         <L 248>
    var_2 = wp::extract(var_sig, var_1);
    var_4 = wp::extract(var_sig, var_3);
    var_5 = wp::add(var_2, var_4);
    var_6 = wp::mul(var_0, var_5);
    // half = 0.5 * (sig[0] - sig[1])                                                         <L 249>
    var_9 = wp::extract(var_sig, var_8);
    var_11 = wp::extract(var_sig, var_10);
    var_12 = wp::sub(var_9, var_11);
    var_13 = wp::mul(var_7, var_12);
    // radius = wp.sqrt(half * half + sig[2] * sig[2])                                        <L 250>
    var_14 = wp::mul(var_13, var_13);
    var_16 = wp::extract(var_sig, var_15);
    var_18 = wp::extract(var_sig, var_17);
    var_19 = wp::mul(var_16, var_18);
    var_20 = wp::add(var_14, var_19);
    var_21 = wp::sqrt(var_20);
    // c2 = 1.0                                                                               <L 251>
    // s2 = 0.0                                                                               <L 252>
    // if radius > 0.0:                                                                       <L 253>
    var_25 = (var_21 > var_24);
    if (var_25) {
        // c2 = half / radius                                                                 <L 254>
        var_26 = wp::div(var_13, var_21);
        // s2 = sig[2] / radius                                                               <L 255>
        var_28 = wp::extract(var_sig, var_27);
        var_29 = wp::div(var_28, var_21);
    }
    var_30 = wp::where(var_25, var_26, var_22);
    var_31 = wp::where(var_25, var_29, var_23);
    // s_a = mean + radius                                                                    <L 256>
    var_32 = wp::add(var_6, var_21);
    // s_b = mean - radius                                                                    <L 257>
    var_33 = wp::sub(var_6, var_21);
    // s_z = sig[3]                                                                           <L 258>
    var_35 = wp::extract(var_sig, var_34);
    // da = wp.float64(s_a)                                                                   <L 260>
    var_36 = wp::float64(var_32);
    // db = wp.float64(s_b)                                                                   <L 261>
    var_37 = wp::float64(var_33);
    // dz = wp.float64(s_z)                                                                   <L 262>
    var_38 = wp::float64(var_35);
    // trial = wp.vec3d(da, db, dz)                                                           <L 263>
    var_39 = wp::vec_t<3, wp::float64>(var_36, var_37, var_38);
    // zpos = 2                                                                               <L 264>
    // if s_z >= s_a:                                                                         <L 265>
    var_41 = (var_35 >= var_32);
    if (var_41) {
        // trial = wp.vec3d(dz, da, db)                                                       <L 266>
        var_42 = wp::vec_t<3, wp::float64>(var_38, var_36, var_37);
        // zpos = 0                                                                           <L 267>
    }
    if (!var_41) {
        // elif s_z >= s_b:                                                                   <L 268>
        var_44 = (var_35 >= var_33);
        if (var_44) {
            // trial = wp.vec3d(da, dz, db)                                                   <L 269>
            var_45 = wp::vec_t<3, wp::float64>(var_36, var_38, var_37);
            // zpos = 1                                                                       <L 270>
        }
        var_47 = wp::where(var_44, var_45, var_39);
        var_48 = wp::where(var_44, var_46, var_40);
    }
    var_49 = wp::where(var_41, var_42, var_47);
    var_50 = wp::where(var_41, var_43, var_48);
    // res = mohr_coulomb_return(                                                             <L 271>
    // trial, wp.float64(sin_phi), wp.float64(sin_psi), wp.float64(k_mc), wp.float64(t), wp.float64(lam_over_2g)       <L 272>
    var_51 = wp::float64(var_sin_phi);
    var_52 = wp::float64(var_sin_psi);
    var_53 = wp::float64(var_k_mc);
    var_54 = wp::float64(var_t);
    var_55 = wp::float64(var_lam_over_2g);
    var_56 = mohr_coulomb_return_0(var_49, var_51, var_52, var_53, var_54, var_55);
    // if res.active == ELASTIC:                                                              <L 274>
    var_57 = &((var_56).active);
    var_60 = wp::load(var_57);
    var_59 = (var_60 == var_58);
    if (var_59) {
        // return sig                                                                         <L 275>
        goto label0;
    }
    // out = res.stress                                                                       <L 276>
    var_61 = &((var_56).stress);
    var_63 = wp::load(var_61);
    var_62 = wp::copy(var_63);
    // new_a = float(out[0])                                                                  <L 277>
    var_65 = wp::extract(var_62, var_64);
    var_66 = wp::float(var_65);
    // new_b = float(out[1])                                                                  <L 278>
    var_68 = wp::extract(var_62, var_67);
    var_69 = wp::float(var_68);
    // new_z = float(out[2])                                                                  <L 279>
    var_71 = wp::extract(var_62, var_70);
    var_72 = wp::float(var_71);
    // if zpos == 0:                                                                          <L 280>
    var_74 = (var_50 == var_73);
    if (var_74) {
        // new_z = float(out[0])                                                              <L 281>
        var_76 = wp::extract(var_62, var_75);
        var_77 = wp::float(var_76);
        // new_a = float(out[1])                                                              <L 282>
        var_79 = wp::extract(var_62, var_78);
        var_80 = wp::float(var_79);
        // new_b = float(out[2])                                                              <L 283>
        var_82 = wp::extract(var_62, var_81);
        var_83 = wp::float(var_82);
    }
    if (!var_74) {
        // elif zpos == 1:                                                                    <L 284>
        var_85 = (var_50 == var_84);
        if (var_85) {
            // new_a = float(out[0])                                                          <L 285>
            var_87 = wp::extract(var_62, var_86);
            var_88 = wp::float(var_87);
            // new_z = float(out[1])                                                          <L 286>
            var_90 = wp::extract(var_62, var_89);
            var_91 = wp::float(var_90);
            // new_b = float(out[2])                                                          <L 287>
            var_93 = wp::extract(var_62, var_92);
            var_94 = wp::float(var_93);
        }
        var_95 = wp::where(var_85, var_88, var_66);
        var_96 = wp::where(var_85, var_94, var_69);
        var_97 = wp::where(var_85, var_91, var_72);
    }
    var_98 = wp::where(var_74, var_80, var_95);
    var_99 = wp::where(var_74, var_83, var_96);
    var_100 = wp::where(var_74, var_77, var_97);
    // new_mean = 0.5 * (new_a + new_b)                                                       <L 288>
    var_102 = wp::add(var_98, var_99);
    var_103 = wp::mul(var_101, var_102);
    // new_half = 0.5 * (new_a - new_b)                                                       <L 289>
    var_105 = wp::sub(var_98, var_99);
    var_106 = wp::mul(var_104, var_105);
    // return wp.vec4(new_mean + new_half * c2, new_mean - new_half * c2, new_half * s2, new_z)       <L 290>
    var_107 = wp::mul(var_106, var_30);
    var_108 = wp::add(var_103, var_107);
    var_109 = wp::mul(var_106, var_30);
    var_110 = wp::sub(var_103, var_109);
    var_111 = wp::mul(var_106, var_31);
    var_112 = wp::vec_t<4, wp::float32>(var_108, var_110, var_111, var_100);
    goto label1;
    //---------
    // reverse
    label1:;
    adj_112 += adj_ret;
    wp::adj_vec_t(var_108, var_110, var_111, var_100, adj_108, adj_110, adj_111, adj_100, adj_112);
    wp::adj_mul(var_106, var_31, adj_106, adj_31, adj_111);
    wp::adj_sub(var_103, var_109, adj_103, adj_109, adj_110);
    wp::adj_mul(var_106, var_30, adj_106, adj_30, adj_109);
    wp::adj_add(var_103, var_107, adj_103, adj_107, adj_108);
    wp::adj_mul(var_106, var_30, adj_106, adj_30, adj_107);
    // adj: return wp.vec4(new_mean + new_half * c2, new_mean - new_half * c2, new_half * s2, new_z)  <L 290>
    wp::adj_mul(var_104, var_105, adj_104, adj_105, adj_106);
    wp::adj_sub(var_98, var_99, adj_98, adj_99, adj_105);
    // adj: new_half = 0.5 * (new_a - new_b)                                                  <L 289>
    wp::adj_mul(var_101, var_102, adj_101, adj_102, adj_103);
    wp::adj_add(var_98, var_99, adj_98, adj_99, adj_102);
    // adj: new_mean = 0.5 * (new_a + new_b)                                                  <L 288>
    wp::adj_where(var_74, var_77, var_97, adj_74, adj_77, adj_97, adj_100);
    wp::adj_where(var_74, var_83, var_96, adj_74, adj_83, adj_96, adj_99);
    wp::adj_where(var_74, var_80, var_95, adj_74, adj_80, adj_95, adj_98);
    if (!var_74) {
        wp::adj_where(var_85, var_91, var_72, adj_85, adj_91, adj_72, adj_97);
        wp::adj_where(var_85, var_94, var_69, adj_85, adj_94, adj_69, adj_96);
        wp::adj_where(var_85, var_88, var_66, adj_85, adj_88, adj_66, adj_95);
        if (var_85) {
            wp::adj_float(var_93, adj_93, adj_94);
            wp::adj_extract(var_62, var_92, adj_62, adj_92, adj_93);
            // adj: new_b = float(out[2])                                                     <L 287>
            wp::adj_float(var_90, adj_90, adj_91);
            wp::adj_extract(var_62, var_89, adj_62, adj_89, adj_90);
            // adj: new_z = float(out[1])                                                     <L 286>
            wp::adj_float(var_87, adj_87, adj_88);
            wp::adj_extract(var_62, var_86, adj_62, adj_86, adj_87);
            // adj: new_a = float(out[0])                                                     <L 285>
        }
        // adj: elif zpos == 1:                                                               <L 284>
    }
    if (var_74) {
        wp::adj_float(var_82, adj_82, adj_83);
        wp::adj_extract(var_62, var_81, adj_62, adj_81, adj_82);
        // adj: new_b = float(out[2])                                                         <L 283>
        wp::adj_float(var_79, adj_79, adj_80);
        wp::adj_extract(var_62, var_78, adj_62, adj_78, adj_79);
        // adj: new_a = float(out[1])                                                         <L 282>
        wp::adj_float(var_76, adj_76, adj_77);
        wp::adj_extract(var_62, var_75, adj_62, adj_75, adj_76);
        // adj: new_z = float(out[0])                                                         <L 281>
    }
    // adj: if zpos == 0:                                                                     <L 280>
    wp::adj_float(var_71, adj_71, adj_72);
    wp::adj_extract(var_62, var_70, adj_62, adj_70, adj_71);
    // adj: new_z = float(out[2])                                                             <L 279>
    wp::adj_float(var_68, adj_68, adj_69);
    wp::adj_extract(var_62, var_67, adj_62, adj_67, adj_68);
    // adj: new_b = float(out[1])                                                             <L 278>
    wp::adj_float(var_65, adj_65, adj_66);
    wp::adj_extract(var_62, var_64, adj_62, adj_64, adj_65);
    // adj: new_a = float(out[0])                                                             <L 277>
    wp::adj_copy(var_63, adj_61, adj_62);
    adj_56.stress += adj_61;
    // adj: out = res.stress                                                                  <L 276>
    if (var_59) {
        label0:;
        adj_sig += adj_ret;
        // adj: return sig                                                                    <L 275>
    }
    adj_56.active = adj_57;
    // adj: if res.active == ELASTIC:                                                         <L 274>
    adj_mohr_coulomb_return_0(var_49, var_51, var_52, var_53, var_54, var_55, adj_49, adj_51, adj_52, adj_53, adj_54, adj_55, adj_56);
    wp::adj_float64(var_lam_over_2g, adj_lam_over_2g, adj_55);
    wp::adj_float64(var_t, adj_t, adj_54);
    wp::adj_float64(var_k_mc, adj_k_mc, adj_53);
    wp::adj_float64(var_sin_psi, adj_sin_psi, adj_52);
    wp::adj_float64(var_sin_phi, adj_sin_phi, adj_51);
    // adj: trial, wp.float64(sin_phi), wp.float64(sin_psi), wp.float64(k_mc), wp.float64(t), wp.float64(lam_over_2g)  <L 272>
    // adj: res = mohr_coulomb_return(                                                        <L 271>
    wp::adj_where(var_41, var_43, var_48, adj_41, adj_43, adj_48, adj_50);
    wp::adj_where(var_41, var_42, var_47, adj_41, adj_42, adj_47, adj_49);
    if (!var_41) {
        wp::adj_where(var_44, var_46, var_40, adj_44, adj_46, adj_40, adj_48);
        wp::adj_where(var_44, var_45, var_39, adj_44, adj_45, adj_39, adj_47);
        if (var_44) {
            // adj: zpos = 1                                                                  <L 270>
            wp::adj_vec_t(var_36, var_38, var_37, adj_36, adj_38, adj_37, adj_45);
            // adj: trial = wp.vec3d(da, dz, db)                                              <L 269>
        }
        // adj: elif s_z >= s_b:                                                              <L 268>
    }
    if (var_41) {
        // adj: zpos = 0                                                                      <L 267>
        wp::adj_vec_t(var_38, var_36, var_37, adj_38, adj_36, adj_37, adj_42);
        // adj: trial = wp.vec3d(dz, da, db)                                                  <L 266>
    }
    // adj: if s_z >= s_a:                                                                    <L 265>
    // adj: zpos = 2                                                                          <L 264>
    wp::adj_vec_t(var_36, var_37, var_38, adj_36, adj_37, adj_38, adj_39);
    // adj: trial = wp.vec3d(da, db, dz)                                                      <L 263>
    wp::adj_float64(var_35, adj_35, adj_38);
    // adj: dz = wp.float64(s_z)                                                              <L 262>
    wp::adj_float64(var_33, adj_33, adj_37);
    // adj: db = wp.float64(s_b)                                                              <L 261>
    wp::adj_float64(var_32, adj_32, adj_36);
    // adj: da = wp.float64(s_a)                                                              <L 260>
    wp::adj_extract(var_sig, var_34, adj_sig, adj_34, adj_35);
    // adj: s_z = sig[3]                                                                      <L 258>
    wp::adj_sub(var_6, var_21, adj_6, adj_21, adj_33);
    // adj: s_b = mean - radius                                                               <L 257>
    wp::adj_add(var_6, var_21, adj_6, adj_21, adj_32);
    // adj: s_a = mean + radius                                                               <L 256>
    wp::adj_where(var_25, var_29, var_23, adj_25, adj_29, adj_23, adj_31);
    wp::adj_where(var_25, var_26, var_22, adj_25, adj_26, adj_22, adj_30);
    if (var_25) {
        wp::adj_div(var_28, var_21, var_29, adj_28, adj_21, adj_29);
        wp::adj_extract(var_sig, var_27, adj_sig, adj_27, adj_28);
        // adj: s2 = sig[2] / radius                                                          <L 255>
        wp::adj_div(var_13, var_21, var_26, adj_13, adj_21, adj_26);
        // adj: c2 = half / radius                                                            <L 254>
    }
    // adj: if radius > 0.0:                                                                  <L 253>
    // adj: s2 = 0.0                                                                          <L 252>
    // adj: c2 = 1.0                                                                          <L 251>
    wp::adj_sqrt(var_20, var_21, adj_20, adj_21);
    wp::adj_add(var_14, var_19, adj_14, adj_19, adj_20);
    wp::adj_mul(var_16, var_18, adj_16, adj_18, adj_19);
    wp::adj_extract(var_sig, var_17, adj_sig, adj_17, adj_18);
    wp::adj_extract(var_sig, var_15, adj_sig, adj_15, adj_16);
    wp::adj_mul(var_13, var_13, adj_13, adj_13, adj_14);
    // adj: radius = wp.sqrt(half * half + sig[2] * sig[2])                                   <L 250>
    wp::adj_mul(var_7, var_12, adj_7, adj_12, adj_13);
    wp::adj_sub(var_9, var_11, adj_9, adj_11, adj_12);
    wp::adj_extract(var_sig, var_10, adj_sig, adj_10, adj_11);
    wp::adj_extract(var_sig, var_8, adj_sig, adj_8, adj_9);
    // adj: half = 0.5 * (sig[0] - sig[1])                                                    <L 249>
    wp::adj_mul(var_0, var_5, adj_0, adj_5, adj_6);
    wp::adj_add(var_2, var_4, adj_2, adj_4, adj_5);
    wp::adj_extract(var_sig, var_3, adj_sig, adj_3, adj_4);
    wp::adj_extract(var_sig, var_1, adj_sig, adj_1, adj_2);
    // adj: mean = 0.5 * (sig[0] + sig[1])                                                    <L 248>
    // adj: def plane_strain_return(                                                          <L 244>
    return;
}


// /work/main/src/matgns/mpm/kernels.py:248
static void adj_particle_kernels__locals__constitutive_update_0(
    wp::int32 var_p,
    wp::mat_t<2, 2, wp::float32> var_vel_grad,
    wp::float32 var_dt,
    SceneParams_cc0d9e86 var_sp,
    wp::array_t<wp::vec_t<4, wp::float32>> var_stress,
    wp::array_t<wp::float32> var_volume,
    wp::int32 & adj_p,
    wp::mat_t<2, 2, wp::float32> & adj_vel_grad,
    wp::float32 & adj_dt,
    SceneParams_cc0d9e86 & adj_sp,
    wp::array_t<wp::vec_t<4, wp::float32>> & adj_stress,
    wp::array_t<wp::float32> & adj_volume,
    wp::vec_t<4, wp::float32> & adj_ret)
{
    //---------
    // primal vars
    const wp::float32 var_0 = 0.5;
    wp::mat_t<2, 2, wp::float32> var_1;
    wp::mat_t<2, 2, wp::float32> var_2;
    wp::mat_t<2, 2, wp::float32> var_3;
    wp::mat_t<2, 2, wp::float32> var_4;
    const wp::float32 var_5 = 0.5;
    wp::mat_t<2, 2, wp::float32> var_6;
    wp::mat_t<2, 2, wp::float32> var_7;
    wp::mat_t<2, 2, wp::float32> var_8;
    wp::mat_t<2, 2, wp::float32> var_9;
    wp::vec_t<4, wp::float32>* var_10;
    wp::vec_t<4, wp::float32> var_11;
    wp::vec_t<4, wp::float32> var_12;
    const wp::int32 var_13 = 0;
    wp::float32 var_14;
    const wp::int32 var_15 = 2;
    wp::float32 var_16;
    const wp::int32 var_17 = 2;
    wp::float32 var_18;
    const wp::int32 var_19 = 1;
    wp::float32 var_20;
    wp::mat_t<2, 2, wp::float32> var_21;
    wp::mat_t<2, 2, wp::float32> var_22;
    wp::mat_t<2, 2, wp::float32> var_23;
    wp::mat_t<2, 2, wp::float32> var_24;
    wp::mat_t<2, 2, wp::float32> var_25;
    const wp::int32 var_26 = 0;
    const wp::int32 var_27 = 0;
    wp::float32 var_28;
    const wp::int32 var_29 = 1;
    const wp::int32 var_30 = 1;
    wp::float32 var_31;
    wp::float32 var_32;
    wp::float32* var_33;
    wp::float32 var_34;
    wp::float32 var_35;
    const wp::int32 var_36 = 2;
    wp::mat_t<2, 2, wp::float32> var_37;
    wp::mat_t<2, 2, wp::float32> var_38;
    wp::mat_t<2, 2, wp::float32> var_39;
    const wp::float32 var_40 = 2.0;
    wp::float32* var_41;
    wp::float32 var_42;
    wp::float32 var_43;
    wp::mat_t<2, 2, wp::float32> var_44;
    wp::mat_t<2, 2, wp::float32> var_45;
    const wp::int32 var_46 = 0;
    const wp::int32 var_47 = 0;
    wp::float32 var_48;
    const wp::int32 var_49 = 1;
    const wp::int32 var_50 = 1;
    wp::float32 var_51;
    const wp::float32 var_52 = 0.5;
    const wp::int32 var_53 = 0;
    const wp::int32 var_54 = 1;
    wp::float32 var_55;
    const wp::int32 var_56 = 1;
    const wp::int32 var_57 = 0;
    wp::float32 var_58;
    wp::float32 var_59;
    wp::float32 var_60;
    const wp::int32 var_61 = 3;
    wp::float32 var_62;
    wp::float32* var_63;
    wp::float32 var_64;
    wp::float32 var_65;
    wp::float32 var_66;
    wp::vec_t<4, wp::float32> var_67;
    wp::float32* var_68;
    wp::float32* var_69;
    wp::float32* var_70;
    wp::float32* var_71;
    wp::float32* var_72;
    const wp::float32 var_73 = 2.0;
    wp::float32* var_74;
    wp::float32 var_75;
    wp::float32 var_76;
    wp::float32 var_77;
    wp::float32 var_78;
    wp::vec_t<4, wp::float32> var_79;
    wp::float32 var_80;
    wp::float32 var_81;
    wp::float32 var_82;
    wp::float32 var_83;
    wp::float32* var_84;
    const wp::int32 var_85 = 2;
    wp::mat_t<2, 2, wp::float32> var_86;
    wp::mat_t<2, 2, wp::float32> var_87;
    wp::mat_t<2, 2, wp::float32> var_88;
    wp::float32 var_89;
    wp::float32 var_90;
    wp::float32 var_91;
    //---------
    // dual vars
    wp::float32 adj_0 = {};
    wp::mat_t<2, 2, wp::float32> adj_1 = {};
    wp::mat_t<2, 2, wp::float32> adj_2 = {};
    wp::mat_t<2, 2, wp::float32> adj_3 = {};
    wp::mat_t<2, 2, wp::float32> adj_4 = {};
    wp::float32 adj_5 = {};
    wp::mat_t<2, 2, wp::float32> adj_6 = {};
    wp::mat_t<2, 2, wp::float32> adj_7 = {};
    wp::mat_t<2, 2, wp::float32> adj_8 = {};
    wp::mat_t<2, 2, wp::float32> adj_9 = {};
    wp::vec_t<4, wp::float32> adj_10 = {};
    wp::vec_t<4, wp::float32> adj_11 = {};
    wp::vec_t<4, wp::float32> adj_12 = {};
    wp::int32 adj_13 = {};
    wp::float32 adj_14 = {};
    wp::int32 adj_15 = {};
    wp::float32 adj_16 = {};
    wp::int32 adj_17 = {};
    wp::float32 adj_18 = {};
    wp::int32 adj_19 = {};
    wp::float32 adj_20 = {};
    wp::mat_t<2, 2, wp::float32> adj_21 = {};
    wp::mat_t<2, 2, wp::float32> adj_22 = {};
    wp::mat_t<2, 2, wp::float32> adj_23 = {};
    wp::mat_t<2, 2, wp::float32> adj_24 = {};
    wp::mat_t<2, 2, wp::float32> adj_25 = {};
    wp::int32 adj_26 = {};
    wp::int32 adj_27 = {};
    wp::float32 adj_28 = {};
    wp::int32 adj_29 = {};
    wp::int32 adj_30 = {};
    wp::float32 adj_31 = {};
    wp::float32 adj_32 = {};
    wp::float32 adj_33 = {};
    wp::float32 adj_34 = {};
    wp::float32 adj_35 = {};
    wp::int32 adj_36 = {};
    wp::mat_t<2, 2, wp::float32> adj_37 = {};
    wp::mat_t<2, 2, wp::float32> adj_38 = {};
    wp::mat_t<2, 2, wp::float32> adj_39 = {};
    wp::float32 adj_40 = {};
    wp::float32 adj_41 = {};
    wp::float32 adj_42 = {};
    wp::float32 adj_43 = {};
    wp::mat_t<2, 2, wp::float32> adj_44 = {};
    wp::mat_t<2, 2, wp::float32> adj_45 = {};
    wp::int32 adj_46 = {};
    wp::int32 adj_47 = {};
    wp::float32 adj_48 = {};
    wp::int32 adj_49 = {};
    wp::int32 adj_50 = {};
    wp::float32 adj_51 = {};
    wp::float32 adj_52 = {};
    wp::int32 adj_53 = {};
    wp::int32 adj_54 = {};
    wp::float32 adj_55 = {};
    wp::int32 adj_56 = {};
    wp::int32 adj_57 = {};
    wp::float32 adj_58 = {};
    wp::float32 adj_59 = {};
    wp::float32 adj_60 = {};
    wp::int32 adj_61 = {};
    wp::float32 adj_62 = {};
    wp::float32 adj_63 = {};
    wp::float32 adj_64 = {};
    wp::float32 adj_65 = {};
    wp::float32 adj_66 = {};
    wp::vec_t<4, wp::float32> adj_67 = {};
    wp::float32 adj_68 = {};
    wp::float32 adj_69 = {};
    wp::float32 adj_70 = {};
    wp::float32 adj_71 = {};
    wp::float32 adj_72 = {};
    wp::float32 adj_73 = {};
    wp::float32 adj_74 = {};
    wp::float32 adj_75 = {};
    wp::float32 adj_76 = {};
    wp::float32 adj_77 = {};
    wp::float32 adj_78 = {};
    wp::vec_t<4, wp::float32> adj_79 = {};
    wp::float32 adj_80 = {};
    wp::float32 adj_81 = {};
    wp::float32 adj_82 = {};
    wp::float32 adj_83 = {};
    wp::float32 adj_84 = {};
    wp::int32 adj_85 = {};
    wp::mat_t<2, 2, wp::float32> adj_86 = {};
    wp::mat_t<2, 2, wp::float32> adj_87 = {};
    wp::mat_t<2, 2, wp::float32> adj_88 = {};
    wp::float32 adj_89 = {};
    wp::float32 adj_90 = {};
    wp::float32 adj_91 = {};
    //---------
    // forward
    // def constitutive_update(                                                               <L 249>
    // de = 0.5 * (vel_grad + wp.transpose(vel_grad)) * dt  # plane strain: d eps_zz = 0       <L 258>
    var_1 = wp::transpose(var_vel_grad);
    var_2 = wp::add(var_vel_grad, var_1);
    var_3 = wp::mul(var_0, var_2);
    var_4 = wp::mul(var_3, var_dt);
    // spin = 0.5 * (vel_grad - wp.transpose(vel_grad)) * dt                                  <L 259>
    var_6 = wp::transpose(var_vel_grad);
    var_7 = wp::sub(var_vel_grad, var_6);
    var_8 = wp::mul(var_5, var_7);
    var_9 = wp::mul(var_8, var_dt);
    // sig = stress[p]                                                                        <L 260>
    var_10 = wp::address(var_stress, var_p);
    var_12 = wp::load(var_10);
    var_11 = wp::copy(var_12);
    // sig2 = wp.mat22(sig[0], sig[2], sig[2], sig[1])                                        <L 261>
    var_14 = wp::extract(var_11, var_13);
    var_16 = wp::extract(var_11, var_15);
    var_18 = wp::extract(var_11, var_17);
    var_20 = wp::extract(var_11, var_19);
    var_21 = wp::mat_t<2, 2, wp::float32>(var_14, var_16, var_18, var_20);
    // sig2 = sig2 + spin * sig2 - sig2 * spin                                                <L 262>
    var_22 = wp::mul(var_9, var_21);
    var_23 = wp::add(var_21, var_22);
    var_24 = wp::mul(var_21, var_9);
    var_25 = wp::sub(var_23, var_24);
    // tr = de[0, 0] + de[1, 1]                                                               <L 263>
    var_28 = wp::extract(var_4, var_26, var_27);
    var_31 = wp::extract(var_4, var_29, var_30);
    var_32 = wp::add(var_28, var_31);
    // sig2 = sig2 + sp.lam * tr * wp.identity(n=2, dtype=float) + 2.0 * sp.shear * de        <L 264>
    var_33 = &((var_sp).lam);
    var_35 = wp::load(var_33);
    var_34 = wp::mul(var_35, var_32);
    var_37 = wp::identity<2, wp::float32>();
    var_38 = wp::mul(var_34, var_37);
    var_39 = wp::add(var_25, var_38);
    var_41 = &((var_sp).shear);
    var_43 = wp::load(var_41);
    var_42 = wp::mul(var_40, var_43);
    var_44 = wp::mul(var_42, var_4);
    var_45 = wp::add(var_39, var_44);
    // trial = wp.vec4(sig2[0, 0], sig2[1, 1], 0.5 * (sig2[0, 1] + sig2[1, 0]), sig[3] + sp.lam * tr)       <L 265>
    var_48 = wp::extract(var_45, var_46, var_47);
    var_51 = wp::extract(var_45, var_49, var_50);
    var_55 = wp::extract(var_45, var_53, var_54);
    var_58 = wp::extract(var_45, var_56, var_57);
    var_59 = wp::add(var_55, var_58);
    var_60 = wp::mul(var_52, var_59);
    var_62 = wp::extract(var_11, var_61);
    var_63 = &((var_sp).lam);
    var_65 = wp::load(var_63);
    var_64 = wp::mul(var_65, var_32);
    var_66 = wp::add(var_62, var_64);
    var_67 = wp::vec_t<4, wp::float32>(var_48, var_51, var_60, var_66);
    // new_sig = plane_strain_return(trial, sp.sin_phi, sp.sin_psi, sp.k_mc, sp.tension, sp.lam / (2.0 * sp.shear))       <L 266>
    var_68 = &((var_sp).sin_phi);
    var_69 = &((var_sp).sin_psi);
    var_70 = &((var_sp).k_mc);
    var_71 = &((var_sp).tension);
    var_72 = &((var_sp).lam);
    var_74 = &((var_sp).shear);
    var_76 = wp::load(var_74);
    var_75 = wp::mul(var_73, var_76);
    var_78 = wp::load(var_72);
    var_77 = wp::div(var_78, var_75);
    var_80 = wp::load(var_68);
    var_81 = wp::load(var_69);
    var_82 = wp::load(var_70);
    var_83 = wp::load(var_71);
    var_79 = plane_strain_return_0(var_67, var_80, var_81, var_82, var_83, var_77);
    // stress[p] = new_sig                                                                    <L 267>
    // wp::array_store(var_stress, var_p, var_79);
    // volume[p] = volume[p] * wp.determinant(wp.identity(n=2, dtype=float) + vel_grad * dt)       <L 268>
    var_84 = wp::address(var_volume, var_p);
    var_86 = wp::identity<2, wp::float32>();
    var_87 = wp::mul(var_vel_grad, var_dt);
    var_88 = wp::add(var_86, var_87);
    var_89 = wp::determinant(var_88);
    var_91 = wp::load(var_84);
    var_90 = wp::mul(var_91, var_89);
    // wp::array_store(var_volume, var_p, var_90);
    // return new_sig                                                                         <L 269>
    goto label0;
    //---------
    // reverse
    label0:;
    adj_79 += adj_ret;
    // adj: return new_sig                                                                    <L 269>
    wp::adj_array_store(var_volume, var_p, var_90, adj_volume, adj_p, adj_90);
    wp::adj_mul(var_91, var_89, adj_84, adj_89, adj_90);
    wp::adj_determinant(var_88, adj_88, adj_89);
    wp::adj_add(var_86, var_87, adj_86, adj_87, adj_88);
    wp::adj_mul(var_vel_grad, var_dt, adj_vel_grad, adj_dt, adj_87);
    wp::adj_address(var_volume, var_p, adj_volume, adj_p, adj_84);
    // adj: volume[p] = volume[p] * wp.determinant(wp.identity(n=2, dtype=float) + vel_grad * dt)  <L 268>
    wp::adj_array_store(var_stress, var_p, var_79, adj_stress, adj_p, adj_79);
    // adj: stress[p] = new_sig                                                               <L 267>
    adj_plane_strain_return_0(var_67, var_80, var_81, var_82, var_83, var_77, adj_67, adj_68, adj_69, adj_70, adj_71, adj_77, adj_79);
    wp::adj_div(var_78, var_75, var_77, adj_72, adj_75, adj_77);
    wp::adj_mul(var_73, var_76, adj_73, adj_74, adj_75);
    adj_sp.shear += adj_74;
    adj_sp.lam += adj_72;
    adj_sp.tension += adj_71;
    adj_sp.k_mc += adj_70;
    adj_sp.sin_psi += adj_69;
    adj_sp.sin_phi += adj_68;
    // adj: new_sig = plane_strain_return(trial, sp.sin_phi, sp.sin_psi, sp.k_mc, sp.tension, sp.lam / (2.0 * sp.shear))  <L 266>
    wp::adj_vec_t(var_48, var_51, var_60, var_66, adj_48, adj_51, adj_60, adj_66, adj_67);
    wp::adj_add(var_62, var_64, adj_62, adj_64, adj_66);
    wp::adj_mul(var_65, var_32, adj_63, adj_32, adj_64);
    adj_sp.lam += adj_63;
    wp::adj_extract(var_11, var_61, adj_11, adj_61, adj_62);
    wp::adj_mul(var_52, var_59, adj_52, adj_59, adj_60);
    wp::adj_add(var_55, var_58, adj_55, adj_58, adj_59);
    wp::adj_extract(var_45, var_56, var_57, adj_45, adj_56, adj_57, adj_58);
    wp::adj_extract(var_45, var_53, var_54, adj_45, adj_53, adj_54, adj_55);
    wp::adj_extract(var_45, var_49, var_50, adj_45, adj_49, adj_50, adj_51);
    wp::adj_extract(var_45, var_46, var_47, adj_45, adj_46, adj_47, adj_48);
    // adj: trial = wp.vec4(sig2[0, 0], sig2[1, 1], 0.5 * (sig2[0, 1] + sig2[1, 0]), sig[3] + sp.lam * tr)  <L 265>
    wp::adj_add(var_39, var_44, adj_39, adj_44, adj_45);
    wp::adj_mul(var_42, var_4, adj_42, adj_4, adj_44);
    wp::adj_mul(var_40, var_43, adj_40, adj_41, adj_42);
    adj_sp.shear += adj_41;
    wp::adj_add(var_25, var_38, adj_25, adj_38, adj_39);
    wp::adj_mul(var_34, var_37, adj_34, adj_37, adj_38);
    wp::adj_mul(var_35, var_32, adj_33, adj_32, adj_34);
    adj_sp.lam += adj_33;
    // adj: sig2 = sig2 + sp.lam * tr * wp.identity(n=2, dtype=float) + 2.0 * sp.shear * de   <L 264>
    wp::adj_add(var_28, var_31, adj_28, adj_31, adj_32);
    wp::adj_extract(var_4, var_29, var_30, adj_4, adj_29, adj_30, adj_31);
    wp::adj_extract(var_4, var_26, var_27, adj_4, adj_26, adj_27, adj_28);
    // adj: tr = de[0, 0] + de[1, 1]                                                          <L 263>
    wp::adj_sub(var_23, var_24, adj_23, adj_24, adj_25);
    wp::adj_mul(var_21, var_9, adj_21, adj_9, adj_24);
    wp::adj_add(var_21, var_22, adj_21, adj_22, adj_23);
    wp::adj_mul(var_9, var_21, adj_9, adj_21, adj_22);
    // adj: sig2 = sig2 + spin * sig2 - sig2 * spin                                           <L 262>
    wp::adj_mat_t(var_14, var_16, var_18, var_20, adj_14, adj_16, adj_18, adj_20, adj_21);
    wp::adj_extract(var_11, var_19, adj_11, adj_19, adj_20);
    wp::adj_extract(var_11, var_17, adj_11, adj_17, adj_18);
    wp::adj_extract(var_11, var_15, adj_11, adj_15, adj_16);
    wp::adj_extract(var_11, var_13, adj_11, adj_13, adj_14);
    // adj: sig2 = wp.mat22(sig[0], sig[2], sig[2], sig[1])                                   <L 261>
    wp::adj_copy(var_12, adj_10, adj_11);
    wp::adj_address(var_stress, var_p, adj_stress, adj_p, adj_10);
    // adj: sig = stress[p]                                                                   <L 260>
    wp::adj_mul(var_8, var_dt, adj_8, adj_dt, adj_9);
    wp::adj_mul(var_5, var_7, adj_5, adj_7, adj_8);
    wp::adj_sub(var_vel_grad, var_6, adj_vel_grad, adj_6, adj_7);
    wp::adj_transpose(var_vel_grad, adj_vel_grad, adj_6);
    // adj: spin = 0.5 * (vel_grad - wp.transpose(vel_grad)) * dt                             <L 259>
    wp::adj_mul(var_3, var_dt, adj_3, adj_dt, adj_4);
    wp::adj_mul(var_0, var_2, adj_0, adj_2, adj_3);
    wp::adj_add(var_vel_grad, var_1, adj_vel_grad, adj_1, adj_2);
    wp::adj_transpose(var_vel_grad, adj_vel_grad, adj_1);
    // adj: de = 0.5 * (vel_grad + wp.transpose(vel_grad)) * dt  # plane strain: d eps_zz = 0  <L 258>
    // adj: def constitutive_update(                                                          <L 249>
    return;
}


// /work/main/src/matgns/mpm/kernels.py:231
static void adj_particle_kernels__locals__velocity_gradient_0(
    wp::int32 var_p,
    wp::int32 var_s,
    wp::vec_t<2, wp::float32> var_x,
    GridSpec_2badfcc9 var_grid,
    wp::array_t<wp::vec_t<2, wp::float32>> var_grid_v,
    wp::int32 & adj_p,
    wp::int32 & adj_s,
    wp::vec_t<2, wp::float32> & adj_x,
    GridSpec_2badfcc9 & adj_grid,
    wp::array_t<wp::vec_t<2, wp::float32>> & adj_grid_v,
    wp::mat_t<2, 2, wp::float32> & adj_ret)
{
    //---------
    // primal vars
    wp::vec_t<2, wp::float32> var_0;
    const wp::int32 var_1 = 0;
    wp::float32 var_2;
    const wp::int32 var_3 = 0;
    wp::vec_t<4, wp::float32> var_4;
    const wp::int32 var_5 = 1;
    wp::float32 var_6;
    wp::vec_t<4, wp::float32> var_7;
    const wp::int32 var_8 = 0;
    wp::float32 var_9;
    wp::vec_t<3, wp::float32> var_10;
    const wp::int32 var_11 = 1;
    wp::float32 var_12;
    wp::vec_t<3, wp::float32> var_13;
    const wp::int32 var_14 = 0;
    wp::float32 var_15;
    wp::int32 var_16;
    const wp::int32 var_17 = 0;
    wp::float32 var_18;
    wp::int32 var_19;
    const wp::float32 var_20 = 0.0;
    const wp::float32 var_21 = 0.0;
    const wp::float32 var_22 = 0.0;
    const wp::float32 var_23 = 0.0;
    wp::mat_t<2, 2, wp::float32> var_24;
    const wp::int32 var_25 = 0;
    const wp::int32 var_26 = 0;
    wp::float32 var_27;
    const wp::int32 var_28 = 1;
    wp::int32 var_29;
    wp::float32 var_30;
    wp::float32 var_31;
    const wp::int32 var_32 = 1;
    wp::int32 var_33;
    wp::float32 var_34;
    wp::float32 var_35;
    wp::float32 var_36;
    wp::vec_t<2, wp::float32> var_37;
    wp::float32* var_38;
    wp::vec_t<2, wp::float32> var_39;
    wp::float32 var_40;
    wp::int32 var_41;
    wp::int32 var_42;
    wp::int32 var_43;
    wp::vec_t<2, wp::float32>* var_44;
    wp::mat_t<2, 2, wp::float32> var_45;
    wp::vec_t<2, wp::float32> var_46;
    wp::mat_t<2, 2, wp::float32> var_47;
    const wp::int32 var_48 = 1;
    wp::float32 var_49;
    const wp::int32 var_50 = 1;
    wp::int32 var_51;
    wp::float32 var_52;
    wp::float32 var_53;
    const wp::int32 var_54 = 1;
    wp::int32 var_55;
    wp::float32 var_56;
    wp::float32 var_57;
    wp::float32 var_58;
    wp::vec_t<2, wp::float32> var_59;
    wp::float32* var_60;
    wp::vec_t<2, wp::float32> var_61;
    wp::float32 var_62;
    wp::int32 var_63;
    wp::int32 var_64;
    wp::int32 var_65;
    wp::vec_t<2, wp::float32>* var_66;
    wp::mat_t<2, 2, wp::float32> var_67;
    wp::vec_t<2, wp::float32> var_68;
    wp::mat_t<2, 2, wp::float32> var_69;
    const wp::int32 var_70 = 1;
    const wp::int32 var_71 = 0;
    wp::float32 var_72;
    const wp::int32 var_73 = 1;
    wp::int32 var_74;
    wp::float32 var_75;
    wp::float32 var_76;
    const wp::int32 var_77 = 1;
    wp::int32 var_78;
    wp::float32 var_79;
    wp::float32 var_80;
    wp::float32 var_81;
    wp::vec_t<2, wp::float32> var_82;
    wp::float32* var_83;
    wp::vec_t<2, wp::float32> var_84;
    wp::float32 var_85;
    wp::int32 var_86;
    wp::int32 var_87;
    wp::int32 var_88;
    wp::vec_t<2, wp::float32>* var_89;
    wp::mat_t<2, 2, wp::float32> var_90;
    wp::vec_t<2, wp::float32> var_91;
    wp::mat_t<2, 2, wp::float32> var_92;
    const wp::int32 var_93 = 1;
    wp::float32 var_94;
    const wp::int32 var_95 = 1;
    wp::int32 var_96;
    wp::float32 var_97;
    wp::float32 var_98;
    const wp::int32 var_99 = 1;
    wp::int32 var_100;
    wp::float32 var_101;
    wp::float32 var_102;
    wp::float32 var_103;
    wp::vec_t<2, wp::float32> var_104;
    wp::float32* var_105;
    wp::vec_t<2, wp::float32> var_106;
    wp::float32 var_107;
    wp::int32 var_108;
    wp::int32 var_109;
    wp::int32 var_110;
    wp::vec_t<2, wp::float32>* var_111;
    wp::mat_t<2, 2, wp::float32> var_112;
    wp::vec_t<2, wp::float32> var_113;
    wp::mat_t<2, 2, wp::float32> var_114;
    //---------
    // dual vars
    wp::vec_t<2, wp::float32> adj_0 = {};
    wp::int32 adj_1 = {};
    wp::float32 adj_2 = {};
    wp::int32 adj_3 = {};
    wp::vec_t<4, wp::float32> adj_4 = {};
    wp::int32 adj_5 = {};
    wp::float32 adj_6 = {};
    wp::vec_t<4, wp::float32> adj_7 = {};
    wp::int32 adj_8 = {};
    wp::float32 adj_9 = {};
    wp::vec_t<3, wp::float32> adj_10 = {};
    wp::int32 adj_11 = {};
    wp::float32 adj_12 = {};
    wp::vec_t<3, wp::float32> adj_13 = {};
    wp::int32 adj_14 = {};
    wp::float32 adj_15 = {};
    wp::int32 adj_16 = {};
    wp::int32 adj_17 = {};
    wp::float32 adj_18 = {};
    wp::int32 adj_19 = {};
    wp::float32 adj_20 = {};
    wp::float32 adj_21 = {};
    wp::float32 adj_22 = {};
    wp::float32 adj_23 = {};
    wp::mat_t<2, 2, wp::float32> adj_24 = {};
    wp::int32 adj_25 = {};
    wp::int32 adj_26 = {};
    wp::float32 adj_27 = {};
    wp::int32 adj_28 = {};
    wp::int32 adj_29 = {};
    wp::float32 adj_30 = {};
    wp::float32 adj_31 = {};
    wp::int32 adj_32 = {};
    wp::int32 adj_33 = {};
    wp::float32 adj_34 = {};
    wp::float32 adj_35 = {};
    wp::float32 adj_36 = {};
    wp::vec_t<2, wp::float32> adj_37 = {};
    wp::float32 adj_38 = {};
    wp::vec_t<2, wp::float32> adj_39 = {};
    wp::float32 adj_40 = {};
    wp::int32 adj_41 = {};
    wp::int32 adj_42 = {};
    wp::int32 adj_43 = {};
    wp::vec_t<2, wp::float32> adj_44 = {};
    wp::mat_t<2, 2, wp::float32> adj_45 = {};
    wp::vec_t<2, wp::float32> adj_46 = {};
    wp::mat_t<2, 2, wp::float32> adj_47 = {};
    wp::int32 adj_48 = {};
    wp::float32 adj_49 = {};
    wp::int32 adj_50 = {};
    wp::int32 adj_51 = {};
    wp::float32 adj_52 = {};
    wp::float32 adj_53 = {};
    wp::int32 adj_54 = {};
    wp::int32 adj_55 = {};
    wp::float32 adj_56 = {};
    wp::float32 adj_57 = {};
    wp::float32 adj_58 = {};
    wp::vec_t<2, wp::float32> adj_59 = {};
    wp::float32 adj_60 = {};
    wp::vec_t<2, wp::float32> adj_61 = {};
    wp::float32 adj_62 = {};
    wp::int32 adj_63 = {};
    wp::int32 adj_64 = {};
    wp::int32 adj_65 = {};
    wp::vec_t<2, wp::float32> adj_66 = {};
    wp::mat_t<2, 2, wp::float32> adj_67 = {};
    wp::vec_t<2, wp::float32> adj_68 = {};
    wp::mat_t<2, 2, wp::float32> adj_69 = {};
    wp::int32 adj_70 = {};
    wp::int32 adj_71 = {};
    wp::float32 adj_72 = {};
    wp::int32 adj_73 = {};
    wp::int32 adj_74 = {};
    wp::float32 adj_75 = {};
    wp::float32 adj_76 = {};
    wp::int32 adj_77 = {};
    wp::int32 adj_78 = {};
    wp::float32 adj_79 = {};
    wp::float32 adj_80 = {};
    wp::float32 adj_81 = {};
    wp::vec_t<2, wp::float32> adj_82 = {};
    wp::float32 adj_83 = {};
    wp::vec_t<2, wp::float32> adj_84 = {};
    wp::float32 adj_85 = {};
    wp::int32 adj_86 = {};
    wp::int32 adj_87 = {};
    wp::int32 adj_88 = {};
    wp::vec_t<2, wp::float32> adj_89 = {};
    wp::mat_t<2, 2, wp::float32> adj_90 = {};
    wp::vec_t<2, wp::float32> adj_91 = {};
    wp::mat_t<2, 2, wp::float32> adj_92 = {};
    wp::int32 adj_93 = {};
    wp::float32 adj_94 = {};
    wp::int32 adj_95 = {};
    wp::int32 adj_96 = {};
    wp::float32 adj_97 = {};
    wp::float32 adj_98 = {};
    wp::int32 adj_99 = {};
    wp::int32 adj_100 = {};
    wp::float32 adj_101 = {};
    wp::float32 adj_102 = {};
    wp::float32 adj_103 = {};
    wp::vec_t<2, wp::float32> adj_104 = {};
    wp::float32 adj_105 = {};
    wp::vec_t<2, wp::float32> adj_106 = {};
    wp::float32 adj_107 = {};
    wp::int32 adj_108 = {};
    wp::int32 adj_109 = {};
    wp::int32 adj_110 = {};
    wp::vec_t<2, wp::float32> adj_111 = {};
    wp::mat_t<2, 2, wp::float32> adj_112 = {};
    wp::vec_t<2, wp::float32> adj_113 = {};
    wp::mat_t<2, 2, wp::float32> adj_114 = {};
    //---------
    // forward
    // def velocity_gradient(p: int, s: int, x: wp.vec2, grid: GridSpec, grid_v: wp.array(dtype=wp.vec2)) -> wp.mat22:       <L 232>
    // fx = grid_coord(x, grid)                                                               <L 233>
    var_0 = grid_coord_0(var_x, var_grid);
    // wx = shape_weights(fx[0], SHAPE)                                                       <L 234>
    var_2 = wp::extract(var_0, var_1);
    var_4 = shape_weights_0(var_2, var_3);
    // wy = shape_weights(fx[1], SHAPE)                                                       <L 235>
    var_6 = wp::extract(var_0, var_5);
    var_7 = shape_weights_0(var_6, var_3);
    // gx = shape_grads(fx[0], SHAPE)                                                         <L 236>
    var_9 = wp::extract(var_0, var_8);
    var_10 = shape_grads_0(var_9, var_3);
    // gy = shape_grads(fx[1], SHAPE)                                                         <L 237>
    var_12 = wp::extract(var_0, var_11);
    var_13 = shape_grads_0(var_12, var_3);
    // bx = int(wx[0])                                                                        <L 238>
    var_15 = wp::extract(var_4, var_14);
    var_16 = wp::int(var_15);
    // by = int(wy[0])                                                                        <L 239>
    var_18 = wp::extract(var_7, var_17);
    var_19 = wp::int(var_18);
    // vel_grad = wp.mat22(0.0, 0.0, 0.0, 0.0)                                                <L 240>
    var_24 = wp::mat_t<2, 2, wp::float32>(var_20, var_21, var_22, var_23);
    // for a in range(SUPPORT):                                                               <L 241>
    // for b in range(SUPPORT):                                                               <L 242>
    // grad = wp.vec2(gx[a] * wy[b + 1], wx[a + 1] * gy[b]) * grid.inv_dx                     <L 243>
    var_27 = wp::extract(var_10, var_25);
    var_29 = wp::add(var_26, var_28);
    var_30 = wp::extract(var_7, var_29);
    var_31 = wp::mul(var_27, var_30);
    var_33 = wp::add(var_25, var_32);
    var_34 = wp::extract(var_4, var_33);
    var_35 = wp::extract(var_13, var_26);
    var_36 = wp::mul(var_34, var_35);
    var_37 = wp::vec_t<2, wp::float32>(var_31, var_36);
    var_38 = &((var_grid).inv_dx);
    var_40 = wp::load(var_38);
    var_39 = wp::mul(var_37, var_40);
    // vel_grad = vel_grad + wp.outer(grid_v[node_index(s, bx + a, by + b, grid)], grad)       <L 244>
    var_41 = wp::add(var_16, var_25);
    var_42 = wp::add(var_19, var_26);
    var_43 = node_index_0(var_s, var_41, var_42, var_grid);
    var_44 = wp::address(var_grid_v, var_43);
    var_46 = wp::load(var_44);
    var_45 = wp::outer(var_46, var_39);
    var_47 = wp::add(var_24, var_45);
    // grad = wp.vec2(gx[a] * wy[b + 1], wx[a + 1] * gy[b]) * grid.inv_dx                     <L 243>
    var_49 = wp::extract(var_10, var_25);
    var_51 = wp::add(var_48, var_50);
    var_52 = wp::extract(var_7, var_51);
    var_53 = wp::mul(var_49, var_52);
    var_55 = wp::add(var_25, var_54);
    var_56 = wp::extract(var_4, var_55);
    var_57 = wp::extract(var_13, var_48);
    var_58 = wp::mul(var_56, var_57);
    var_59 = wp::vec_t<2, wp::float32>(var_53, var_58);
    var_60 = &((var_grid).inv_dx);
    var_62 = wp::load(var_60);
    var_61 = wp::mul(var_59, var_62);
    // vel_grad = vel_grad + wp.outer(grid_v[node_index(s, bx + a, by + b, grid)], grad)       <L 244>
    var_63 = wp::add(var_16, var_25);
    var_64 = wp::add(var_19, var_48);
    var_65 = node_index_0(var_s, var_63, var_64, var_grid);
    var_66 = wp::address(var_grid_v, var_65);
    var_68 = wp::load(var_66);
    var_67 = wp::outer(var_68, var_61);
    var_69 = wp::add(var_47, var_67);
    // for b in range(SUPPORT):                                                               <L 242>
    // grad = wp.vec2(gx[a] * wy[b + 1], wx[a + 1] * gy[b]) * grid.inv_dx                     <L 243>
    var_72 = wp::extract(var_10, var_70);
    var_74 = wp::add(var_71, var_73);
    var_75 = wp::extract(var_7, var_74);
    var_76 = wp::mul(var_72, var_75);
    var_78 = wp::add(var_70, var_77);
    var_79 = wp::extract(var_4, var_78);
    var_80 = wp::extract(var_13, var_71);
    var_81 = wp::mul(var_79, var_80);
    var_82 = wp::vec_t<2, wp::float32>(var_76, var_81);
    var_83 = &((var_grid).inv_dx);
    var_85 = wp::load(var_83);
    var_84 = wp::mul(var_82, var_85);
    // vel_grad = vel_grad + wp.outer(grid_v[node_index(s, bx + a, by + b, grid)], grad)       <L 244>
    var_86 = wp::add(var_16, var_70);
    var_87 = wp::add(var_19, var_71);
    var_88 = node_index_0(var_s, var_86, var_87, var_grid);
    var_89 = wp::address(var_grid_v, var_88);
    var_91 = wp::load(var_89);
    var_90 = wp::outer(var_91, var_84);
    var_92 = wp::add(var_69, var_90);
    // grad = wp.vec2(gx[a] * wy[b + 1], wx[a + 1] * gy[b]) * grid.inv_dx                     <L 243>
    var_94 = wp::extract(var_10, var_70);
    var_96 = wp::add(var_93, var_95);
    var_97 = wp::extract(var_7, var_96);
    var_98 = wp::mul(var_94, var_97);
    var_100 = wp::add(var_70, var_99);
    var_101 = wp::extract(var_4, var_100);
    var_102 = wp::extract(var_13, var_93);
    var_103 = wp::mul(var_101, var_102);
    var_104 = wp::vec_t<2, wp::float32>(var_98, var_103);
    var_105 = &((var_grid).inv_dx);
    var_107 = wp::load(var_105);
    var_106 = wp::mul(var_104, var_107);
    // vel_grad = vel_grad + wp.outer(grid_v[node_index(s, bx + a, by + b, grid)], grad)       <L 244>
    var_108 = wp::add(var_16, var_70);
    var_109 = wp::add(var_19, var_93);
    var_110 = node_index_0(var_s, var_108, var_109, var_grid);
    var_111 = wp::address(var_grid_v, var_110);
    var_113 = wp::load(var_111);
    var_112 = wp::outer(var_113, var_106);
    var_114 = wp::add(var_92, var_112);
    // return vel_grad                                                                        <L 245>
    goto label0;
    //---------
    // reverse
    label0:;
    adj_114 += adj_ret;
    // adj: return vel_grad                                                                   <L 245>
    wp::adj_add(var_92, var_112, adj_92, adj_112, adj_114);
    wp::adj_outer(var_113, var_106, adj_111, adj_106, adj_112);
    wp::adj_address(var_grid_v, var_110, adj_grid_v, adj_110, adj_111);
    adj_node_index_0(var_s, var_108, var_109, var_grid, adj_s, adj_108, adj_109, adj_grid, adj_110);
    wp::adj_add(var_19, var_93, adj_19, adj_93, adj_109);
    wp::adj_add(var_16, var_70, adj_16, adj_70, adj_108);
    // adj: vel_grad = vel_grad + wp.outer(grid_v[node_index(s, bx + a, by + b, grid)], grad)  <L 244>
    wp::adj_mul(var_104, var_107, adj_104, adj_105, adj_106);
    adj_grid.inv_dx += adj_105;
    wp::adj_vec_t(var_98, var_103, adj_98, adj_103, adj_104);
    wp::adj_mul(var_101, var_102, adj_101, adj_102, adj_103);
    wp::adj_extract(var_13, var_93, adj_13, adj_93, adj_102);
    wp::adj_extract(var_4, var_100, adj_4, adj_100, adj_101);
    wp::adj_add(var_70, var_99, adj_70, adj_99, adj_100);
    wp::adj_mul(var_94, var_97, adj_94, adj_97, adj_98);
    wp::adj_extract(var_7, var_96, adj_7, adj_96, adj_97);
    wp::adj_add(var_93, var_95, adj_93, adj_95, adj_96);
    wp::adj_extract(var_10, var_70, adj_10, adj_70, adj_94);
    // adj: grad = wp.vec2(gx[a] * wy[b + 1], wx[a + 1] * gy[b]) * grid.inv_dx                <L 243>
    wp::adj_add(var_69, var_90, adj_69, adj_90, adj_92);
    wp::adj_outer(var_91, var_84, adj_89, adj_84, adj_90);
    wp::adj_address(var_grid_v, var_88, adj_grid_v, adj_88, adj_89);
    adj_node_index_0(var_s, var_86, var_87, var_grid, adj_s, adj_86, adj_87, adj_grid, adj_88);
    wp::adj_add(var_19, var_71, adj_19, adj_71, adj_87);
    wp::adj_add(var_16, var_70, adj_16, adj_70, adj_86);
    // adj: vel_grad = vel_grad + wp.outer(grid_v[node_index(s, bx + a, by + b, grid)], grad)  <L 244>
    wp::adj_mul(var_82, var_85, adj_82, adj_83, adj_84);
    adj_grid.inv_dx += adj_83;
    wp::adj_vec_t(var_76, var_81, adj_76, adj_81, adj_82);
    wp::adj_mul(var_79, var_80, adj_79, adj_80, adj_81);
    wp::adj_extract(var_13, var_71, adj_13, adj_71, adj_80);
    wp::adj_extract(var_4, var_78, adj_4, adj_78, adj_79);
    wp::adj_add(var_70, var_77, adj_70, adj_77, adj_78);
    wp::adj_mul(var_72, var_75, adj_72, adj_75, adj_76);
    wp::adj_extract(var_7, var_74, adj_7, adj_74, adj_75);
    wp::adj_add(var_71, var_73, adj_71, adj_73, adj_74);
    wp::adj_extract(var_10, var_70, adj_10, adj_70, adj_72);
    // adj: grad = wp.vec2(gx[a] * wy[b + 1], wx[a + 1] * gy[b]) * grid.inv_dx                <L 243>
    // adj: for b in range(SUPPORT):                                                          <L 242>
    wp::adj_add(var_47, var_67, adj_47, adj_67, adj_69);
    wp::adj_outer(var_68, var_61, adj_66, adj_61, adj_67);
    wp::adj_address(var_grid_v, var_65, adj_grid_v, adj_65, adj_66);
    adj_node_index_0(var_s, var_63, var_64, var_grid, adj_s, adj_63, adj_64, adj_grid, adj_65);
    wp::adj_add(var_19, var_48, adj_19, adj_48, adj_64);
    wp::adj_add(var_16, var_25, adj_16, adj_25, adj_63);
    // adj: vel_grad = vel_grad + wp.outer(grid_v[node_index(s, bx + a, by + b, grid)], grad)  <L 244>
    wp::adj_mul(var_59, var_62, adj_59, adj_60, adj_61);
    adj_grid.inv_dx += adj_60;
    wp::adj_vec_t(var_53, var_58, adj_53, adj_58, adj_59);
    wp::adj_mul(var_56, var_57, adj_56, adj_57, adj_58);
    wp::adj_extract(var_13, var_48, adj_13, adj_48, adj_57);
    wp::adj_extract(var_4, var_55, adj_4, adj_55, adj_56);
    wp::adj_add(var_25, var_54, adj_25, adj_54, adj_55);
    wp::adj_mul(var_49, var_52, adj_49, adj_52, adj_53);
    wp::adj_extract(var_7, var_51, adj_7, adj_51, adj_52);
    wp::adj_add(var_48, var_50, adj_48, adj_50, adj_51);
    wp::adj_extract(var_10, var_25, adj_10, adj_25, adj_49);
    // adj: grad = wp.vec2(gx[a] * wy[b + 1], wx[a + 1] * gy[b]) * grid.inv_dx                <L 243>
    wp::adj_add(var_24, var_45, adj_24, adj_45, adj_47);
    wp::adj_outer(var_46, var_39, adj_44, adj_39, adj_45);
    wp::adj_address(var_grid_v, var_43, adj_grid_v, adj_43, adj_44);
    adj_node_index_0(var_s, var_41, var_42, var_grid, adj_s, adj_41, adj_42, adj_grid, adj_43);
    wp::adj_add(var_19, var_26, adj_19, adj_26, adj_42);
    wp::adj_add(var_16, var_25, adj_16, adj_25, adj_41);
    // adj: vel_grad = vel_grad + wp.outer(grid_v[node_index(s, bx + a, by + b, grid)], grad)  <L 244>
    wp::adj_mul(var_37, var_40, adj_37, adj_38, adj_39);
    adj_grid.inv_dx += adj_38;
    wp::adj_vec_t(var_31, var_36, adj_31, adj_36, adj_37);
    wp::adj_mul(var_34, var_35, adj_34, adj_35, adj_36);
    wp::adj_extract(var_13, var_26, adj_13, adj_26, adj_35);
    wp::adj_extract(var_4, var_33, adj_4, adj_33, adj_34);
    wp::adj_add(var_25, var_32, adj_25, adj_32, adj_33);
    wp::adj_mul(var_27, var_30, adj_27, adj_30, adj_31);
    wp::adj_extract(var_7, var_29, adj_7, adj_29, adj_30);
    wp::adj_add(var_26, var_28, adj_26, adj_28, adj_29);
    wp::adj_extract(var_10, var_25, adj_10, adj_25, adj_27);
    // adj: grad = wp.vec2(gx[a] * wy[b + 1], wx[a + 1] * gy[b]) * grid.inv_dx                <L 243>
    // adj: for b in range(SUPPORT):                                                          <L 242>
    // adj: for a in range(SUPPORT):                                                          <L 241>
    wp::adj_mat_t(var_20, var_21, var_22, var_23, adj_20, adj_21, adj_22, adj_23, adj_24);
    // adj: vel_grad = wp.mat22(0.0, 0.0, 0.0, 0.0)                                           <L 240>
    wp::adj_extract(var_7, var_17, adj_7, adj_17, adj_18);
    // adj: by = int(wy[0])                                                                   <L 239>
    wp::adj_extract(var_4, var_14, adj_4, adj_14, adj_15);
    // adj: bx = int(wx[0])                                                                   <L 238>
    adj_shape_grads_0(var_12, var_3, adj_12, adj_3, adj_13);
    wp::adj_extract(var_0, var_11, adj_0, adj_11, adj_12);
    // adj: gy = shape_grads(fx[1], SHAPE)                                                    <L 237>
    adj_shape_grads_0(var_9, var_3, adj_9, adj_3, adj_10);
    wp::adj_extract(var_0, var_8, adj_0, adj_8, adj_9);
    // adj: gx = shape_grads(fx[0], SHAPE)                                                    <L 236>
    adj_shape_weights_0(var_6, var_3, adj_6, adj_3, adj_7);
    wp::adj_extract(var_0, var_5, adj_0, adj_5, adj_6);
    // adj: wy = shape_weights(fx[1], SHAPE)                                                  <L 235>
    adj_shape_weights_0(var_2, var_3, adj_2, adj_3, adj_4);
    wp::adj_extract(var_0, var_1, adj_0, adj_1, adj_2);
    // adj: wx = shape_weights(fx[0], SHAPE)                                                  <L 234>
    adj_grid_coord_0(var_x, var_grid, adj_x, adj_grid, adj_0);
    // adj: fx = grid_coord(x, grid)                                                          <L 233>
    // adj: def velocity_gradient(p: int, s: int, x: wp.vec2, grid: GridSpec, grid_v: wp.array(dtype=wp.vec2)) -> wp.mat22:  <L 232>
    return;
}

struct wp_args_particle_kernels__locals__g2p_26a1a98d {
    GridSpec_2badfcc9 grid;
    wp::array_t<SceneParams_cc0d9e86> scenes;
    wp::array_t<wp::int32> scene_of;
    wp::float32 dt;
    wp::float32 flip_ratio;
    wp::int32 apic;
    wp::int32 with_stress;
    wp::array_t<wp::vec_t<2, wp::float32>> grid_v_old;
    wp::array_t<wp::vec_t<2, wp::float32>> grid_v;
    wp::array_t<wp::vec_t<2, wp::float32>> x;
    wp::array_t<wp::vec_t<2, wp::float32>> v;
    wp::array_t<wp::mat_t<2, 2, wp::float32>> affine;
    wp::array_t<wp::vec_t<4, wp::float32>> stress;
    wp::array_t<wp::float32> volume;
    wp::array_t<wp::int32> bad_particle;
};


template <bool wp_linear_contiguous>
static void particle_kernels__locals__g2p_26a1a98d_cpu_kernel_forward(
    wp::launch_bounds_t<1> dim,
    size_t task_index,
    wp_args_particle_kernels__locals__g2p_26a1a98d *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;
    wp_args_particle_kernels__locals__g2p_26a1a98d wp_contiguous_args;
    if constexpr (wp_linear_contiguous)
    {
        wp_contiguous_args = *_wp_args;
        wp_contiguous_args.scenes.strides[0] = sizeof(SceneParams_cc0d9e86);
        wp_contiguous_args.scene_of.strides[0] = sizeof(wp::int32);
        wp_contiguous_args.grid_v_old.strides[0] = sizeof(wp::vec_t<2, wp::float32>);
        wp_contiguous_args.grid_v.strides[0] = sizeof(wp::vec_t<2, wp::float32>);
        wp_contiguous_args.x.strides[0] = sizeof(wp::vec_t<2, wp::float32>);
        wp_contiguous_args.v.strides[0] = sizeof(wp::vec_t<2, wp::float32>);
        wp_contiguous_args.affine.strides[0] = sizeof(wp::mat_t<2, 2, wp::float32>);
        wp_contiguous_args.stress.strides[0] = sizeof(wp::vec_t<4, wp::float32>);
        wp_contiguous_args.volume.strides[0] = sizeof(wp::float32);
        wp_contiguous_args.bad_particle.strides[0] = sizeof(wp::int32);
        _wp_args = &wp_contiguous_args;
    }
    //---------
    // argument vars
    GridSpec_2badfcc9 var_grid = _wp_args->grid;
    wp::array_t<SceneParams_cc0d9e86> var_scenes = _wp_args->scenes;
    wp::array_t<wp::int32> var_scene_of = _wp_args->scene_of;
    wp::float32 var_dt = _wp_args->dt;
    wp::float32 var_flip_ratio = _wp_args->flip_ratio;
    wp::int32 var_apic = _wp_args->apic;
    wp::int32 var_with_stress = _wp_args->with_stress;
    wp::array_t<wp::vec_t<2, wp::float32>> var_grid_v_old = _wp_args->grid_v_old;
    wp::array_t<wp::vec_t<2, wp::float32>> var_grid_v = _wp_args->grid_v;
    wp::array_t<wp::vec_t<2, wp::float32>> var_x = _wp_args->x;
    wp::array_t<wp::vec_t<2, wp::float32>> var_v = _wp_args->v;
    wp::array_t<wp::mat_t<2, 2, wp::float32>> var_affine = _wp_args->affine;
    wp::array_t<wp::vec_t<4, wp::float32>> var_stress = _wp_args->stress;
    wp::array_t<wp::float32> var_volume = _wp_args->volume;
    wp::array_t<wp::int32> var_bad_particle = _wp_args->bad_particle;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::vec_t<2, wp::float32>* var_1;
    bool var_2;
    wp::vec_t<2, wp::float32> var_3;
    bool var_4;
    const wp::int32 var_5 = 0;
    wp::int32 var_6;
    wp::int32* var_7;
    wp::int32 var_8;
    wp::int32 var_9;
    wp::vec_t<2, wp::float32>* var_10;
    wp::vec_t<2, wp::float32> var_11;
    wp::vec_t<2, wp::float32> var_12;
    wp::vec_t<2, wp::float32> var_13;
    const wp::int32 var_14 = 0;
    wp::float32 var_15;
    const wp::int32 var_16 = 0;
    wp::vec_t<4, wp::float32> var_17;
    const wp::int32 var_18 = 1;
    wp::float32 var_19;
    wp::vec_t<4, wp::float32> var_20;
    const wp::int32 var_21 = 0;
    wp::float32 var_22;
    wp::vec_t<3, wp::float32> var_23;
    const wp::int32 var_24 = 1;
    wp::float32 var_25;
    wp::vec_t<3, wp::float32> var_26;
    const wp::int32 var_27 = 0;
    wp::float32 var_28;
    wp::int32 var_29;
    const wp::int32 var_30 = 0;
    wp::float32 var_31;
    wp::int32 var_32;
    const wp::float32 var_33 = 0.0;
    const wp::float32 var_34 = 0.0;
    wp::vec_t<2, wp::float32> var_35;
    const wp::float32 var_36 = 0.0;
    const wp::float32 var_37 = 0.0;
    wp::vec_t<2, wp::float32> var_38;
    const wp::float32 var_39 = 0.0;
    const wp::float32 var_40 = 0.0;
    const wp::float32 var_41 = 0.0;
    const wp::float32 var_42 = 0.0;
    wp::mat_t<2, 2, wp::float32> var_43;
    const wp::float32 var_44 = 0.0;
    const wp::float32 var_45 = 0.0;
    const wp::float32 var_46 = 0.0;
    const wp::float32 var_47 = 0.0;
    wp::mat_t<2, 2, wp::float32> var_48;
    const wp::int32 var_49 = 0;
    const wp::int32 var_50 = 0;
    const wp::int32 var_51 = 1;
    wp::int32 var_52;
    wp::float32 var_53;
    const wp::int32 var_54 = 1;
    wp::int32 var_55;
    wp::float32 var_56;
    wp::float32 var_57;
    wp::float32 var_58;
    const wp::int32 var_59 = 1;
    wp::int32 var_60;
    wp::float32 var_61;
    wp::float32 var_62;
    const wp::int32 var_63 = 1;
    wp::int32 var_64;
    wp::float32 var_65;
    wp::float32 var_66;
    wp::float32 var_67;
    wp::vec_t<2, wp::float32> var_68;
    wp::float32* var_69;
    wp::vec_t<2, wp::float32> var_70;
    wp::float32 var_71;
    wp::int32 var_72;
    wp::int32 var_73;
    wp::int32 var_74;
    wp::vec_t<2, wp::float32>* var_75;
    wp::vec_t<2, wp::float32> var_76;
    wp::vec_t<2, wp::float32> var_77;
    wp::int32 var_78;
    wp::int32* var_79;
    wp::int32 var_80;
    wp::int32 var_81;
    wp::float32 var_82;
    wp::int32 var_83;
    wp::int32* var_84;
    wp::int32 var_85;
    wp::int32 var_86;
    wp::float32 var_87;
    wp::vec_t<2, wp::float32> var_88;
    wp::float32* var_89;
    wp::vec_t<2, wp::float32> var_90;
    wp::float32 var_91;
    wp::vec_t<2, wp::float32> var_92;
    wp::vec_t<2, wp::float32> var_93;
    wp::vec_t<2, wp::float32>* var_94;
    wp::vec_t<2, wp::float32> var_95;
    wp::vec_t<2, wp::float32> var_96;
    wp::vec_t<2, wp::float32> var_97;
    wp::vec_t<2, wp::float32> var_98;
    wp::mat_t<2, 2, wp::float32> var_99;
    wp::mat_t<2, 2, wp::float32> var_100;
    wp::vec_t<2, wp::float32> var_101;
    wp::mat_t<2, 2, wp::float32> var_102;
    wp::mat_t<2, 2, wp::float32> var_103;
    wp::mat_t<2, 2, wp::float32> var_104;
    const wp::int32 var_105 = 1;
    const wp::int32 var_106 = 1;
    wp::int32 var_107;
    wp::float32 var_108;
    const wp::int32 var_109 = 1;
    wp::int32 var_110;
    wp::float32 var_111;
    wp::float32 var_112;
    wp::float32 var_113;
    const wp::int32 var_114 = 1;
    wp::int32 var_115;
    wp::float32 var_116;
    wp::float32 var_117;
    const wp::int32 var_118 = 1;
    wp::int32 var_119;
    wp::float32 var_120;
    wp::float32 var_121;
    wp::float32 var_122;
    wp::vec_t<2, wp::float32> var_123;
    wp::float32* var_124;
    wp::vec_t<2, wp::float32> var_125;
    wp::float32 var_126;
    wp::int32 var_127;
    wp::int32 var_128;
    wp::int32 var_129;
    wp::vec_t<2, wp::float32>* var_130;
    wp::vec_t<2, wp::float32> var_131;
    wp::vec_t<2, wp::float32> var_132;
    wp::int32 var_133;
    wp::int32* var_134;
    wp::int32 var_135;
    wp::int32 var_136;
    wp::float32 var_137;
    wp::int32 var_138;
    wp::int32* var_139;
    wp::int32 var_140;
    wp::int32 var_141;
    wp::float32 var_142;
    wp::vec_t<2, wp::float32> var_143;
    wp::float32* var_144;
    wp::vec_t<2, wp::float32> var_145;
    wp::float32 var_146;
    wp::vec_t<2, wp::float32> var_147;
    wp::vec_t<2, wp::float32> var_148;
    wp::vec_t<2, wp::float32>* var_149;
    wp::vec_t<2, wp::float32> var_150;
    wp::vec_t<2, wp::float32> var_151;
    wp::vec_t<2, wp::float32> var_152;
    wp::vec_t<2, wp::float32> var_153;
    wp::mat_t<2, 2, wp::float32> var_154;
    wp::mat_t<2, 2, wp::float32> var_155;
    wp::vec_t<2, wp::float32> var_156;
    wp::mat_t<2, 2, wp::float32> var_157;
    wp::mat_t<2, 2, wp::float32> var_158;
    wp::mat_t<2, 2, wp::float32> var_159;
    const wp::int32 var_160 = 1;
    const wp::int32 var_161 = 0;
    const wp::int32 var_162 = 1;
    wp::int32 var_163;
    wp::float32 var_164;
    const wp::int32 var_165 = 1;
    wp::int32 var_166;
    wp::float32 var_167;
    wp::float32 var_168;
    wp::float32 var_169;
    const wp::int32 var_170 = 1;
    wp::int32 var_171;
    wp::float32 var_172;
    wp::float32 var_173;
    const wp::int32 var_174 = 1;
    wp::int32 var_175;
    wp::float32 var_176;
    wp::float32 var_177;
    wp::float32 var_178;
    wp::vec_t<2, wp::float32> var_179;
    wp::float32* var_180;
    wp::vec_t<2, wp::float32> var_181;
    wp::float32 var_182;
    wp::int32 var_183;
    wp::int32 var_184;
    wp::int32 var_185;
    wp::vec_t<2, wp::float32>* var_186;
    wp::vec_t<2, wp::float32> var_187;
    wp::vec_t<2, wp::float32> var_188;
    wp::int32 var_189;
    wp::int32* var_190;
    wp::int32 var_191;
    wp::int32 var_192;
    wp::float32 var_193;
    wp::int32 var_194;
    wp::int32* var_195;
    wp::int32 var_196;
    wp::int32 var_197;
    wp::float32 var_198;
    wp::vec_t<2, wp::float32> var_199;
    wp::float32* var_200;
    wp::vec_t<2, wp::float32> var_201;
    wp::float32 var_202;
    wp::vec_t<2, wp::float32> var_203;
    wp::vec_t<2, wp::float32> var_204;
    wp::vec_t<2, wp::float32>* var_205;
    wp::vec_t<2, wp::float32> var_206;
    wp::vec_t<2, wp::float32> var_207;
    wp::vec_t<2, wp::float32> var_208;
    wp::vec_t<2, wp::float32> var_209;
    wp::mat_t<2, 2, wp::float32> var_210;
    wp::mat_t<2, 2, wp::float32> var_211;
    wp::vec_t<2, wp::float32> var_212;
    wp::mat_t<2, 2, wp::float32> var_213;
    wp::mat_t<2, 2, wp::float32> var_214;
    wp::mat_t<2, 2, wp::float32> var_215;
    const wp::int32 var_216 = 1;
    const wp::int32 var_217 = 1;
    wp::int32 var_218;
    wp::float32 var_219;
    const wp::int32 var_220 = 1;
    wp::int32 var_221;
    wp::float32 var_222;
    wp::float32 var_223;
    wp::float32 var_224;
    const wp::int32 var_225 = 1;
    wp::int32 var_226;
    wp::float32 var_227;
    wp::float32 var_228;
    const wp::int32 var_229 = 1;
    wp::int32 var_230;
    wp::float32 var_231;
    wp::float32 var_232;
    wp::float32 var_233;
    wp::vec_t<2, wp::float32> var_234;
    wp::float32* var_235;
    wp::vec_t<2, wp::float32> var_236;
    wp::float32 var_237;
    wp::int32 var_238;
    wp::int32 var_239;
    wp::int32 var_240;
    wp::vec_t<2, wp::float32>* var_241;
    wp::vec_t<2, wp::float32> var_242;
    wp::vec_t<2, wp::float32> var_243;
    wp::int32 var_244;
    wp::int32* var_245;
    wp::int32 var_246;
    wp::int32 var_247;
    wp::float32 var_248;
    wp::int32 var_249;
    wp::int32* var_250;
    wp::int32 var_251;
    wp::int32 var_252;
    wp::float32 var_253;
    wp::vec_t<2, wp::float32> var_254;
    wp::float32* var_255;
    wp::vec_t<2, wp::float32> var_256;
    wp::float32 var_257;
    wp::vec_t<2, wp::float32> var_258;
    wp::vec_t<2, wp::float32> var_259;
    wp::vec_t<2, wp::float32>* var_260;
    wp::vec_t<2, wp::float32> var_261;
    wp::vec_t<2, wp::float32> var_262;
    wp::vec_t<2, wp::float32> var_263;
    wp::vec_t<2, wp::float32> var_264;
    wp::mat_t<2, 2, wp::float32> var_265;
    wp::mat_t<2, 2, wp::float32> var_266;
    wp::vec_t<2, wp::float32> var_267;
    wp::mat_t<2, 2, wp::float32> var_268;
    wp::mat_t<2, 2, wp::float32> var_269;
    wp::mat_t<2, 2, wp::float32> var_270;
    const wp::int32 var_271 = 1;
    bool var_272;
    const wp::float32 var_273 = 4.0;
    wp::float32* var_274;
    wp::float32 var_275;
    wp::float32 var_276;
    wp::float32* var_277;
    wp::float32 var_278;
    wp::float32 var_279;
    const wp::int32 var_280 = 0;
    bool var_281;
    const wp::float32 var_282 = 3.0;
    wp::float32* var_283;
    wp::float32 var_284;
    wp::float32 var_285;
    wp::float32* var_286;
    wp::float32 var_287;
    wp::float32 var_288;
    wp::float32 var_289;
    wp::mat_t<2, 2, wp::float32> var_290;
    wp::vec_t<2, wp::float32>* var_291;
    wp::vec_t<2, wp::float32> var_292;
    wp::vec_t<2, wp::float32> var_293;
    wp::vec_t<2, wp::float32> var_294;
    const wp::float32 var_295 = 1.0;
    wp::float32 var_296;
    wp::vec_t<2, wp::float32> var_297;
    wp::vec_t<2, wp::float32> var_298;
    wp::vec_t<2, wp::float32> var_299;
    wp::vec_t<2, wp::float32> var_300;
    const wp::float32 var_301 = 0.5;
    wp::float32* var_302;
    wp::float32 var_303;
    wp::float32 var_304;
    wp::vec_t<2, wp::float32>* var_305;
    wp::vec_t<2, wp::float32> var_306;
    wp::vec_t<2, wp::float32> var_307;
    bool var_308;
    const wp::int32 var_309 = 0;
    wp::float32 var_310;
    const wp::float32 var_311 = 0.0;
    bool var_312;
    const wp::int32 var_313 = 0;
    wp::float32 var_314;
    wp::float32 var_315;
    bool var_316;
    const wp::float32 var_317 = 0.0;
    const wp::int32 var_318 = 1;
    wp::float32 var_319;
    wp::vec_t<2, wp::float32> var_320;
    const wp::int32 var_321 = 0;
    wp::float32 var_322;
    const wp::float32 var_323 = 0.0;
    wp::float32 var_324;
    const wp::int32 var_325 = 1;
    wp::float32 var_326;
    wp::vec_t<2, wp::float32> var_327;
    wp::vec_t<2, wp::float32> var_328;
    wp::vec_t<2, wp::float32> var_329;
    bool var_330;
    const wp::int32 var_331 = 0;
    wp::float32 var_332;
    wp::float32* var_333;
    bool var_334;
    wp::float32 var_335;
    const wp::int32 var_336 = 0;
    wp::float32 var_337;
    wp::float32* var_338;
    wp::float32 var_339;
    wp::float32 var_340;
    bool var_341;
    wp::float32* var_342;
    const wp::int32 var_343 = 1;
    wp::float32 var_344;
    wp::vec_t<2, wp::float32> var_345;
    wp::float32 var_346;
    const wp::int32 var_347 = 0;
    wp::float32 var_348;
    const wp::float32 var_349 = 0.0;
    wp::float32 var_350;
    const wp::int32 var_351 = 1;
    wp::float32 var_352;
    wp::vec_t<2, wp::float32> var_353;
    wp::vec_t<2, wp::float32> var_354;
    wp::vec_t<2, wp::float32> var_355;
    bool var_356;
    const wp::int32 var_357 = 1;
    wp::float32 var_358;
    const wp::float32 var_359 = 0.0;
    bool var_360;
    const wp::int32 var_361 = 1;
    wp::float32 var_362;
    wp::float32 var_363;
    bool var_364;
    const wp::int32 var_365 = 0;
    wp::float32 var_366;
    const wp::float32 var_367 = 0.0;
    wp::vec_t<2, wp::float32> var_368;
    const wp::int32 var_369 = 0;
    wp::float32 var_370;
    const wp::int32 var_371 = 1;
    wp::float32 var_372;
    const wp::float32 var_373 = 0.0;
    wp::float32 var_374;
    wp::vec_t<2, wp::float32> var_375;
    wp::vec_t<2, wp::float32> var_376;
    wp::vec_t<2, wp::float32> var_377;
    bool var_378;
    const wp::int32 var_379 = 1;
    wp::float32 var_380;
    wp::float32* var_381;
    bool var_382;
    wp::float32 var_383;
    const wp::int32 var_384 = 1;
    wp::float32 var_385;
    wp::float32* var_386;
    wp::float32 var_387;
    wp::float32 var_388;
    bool var_389;
    const wp::int32 var_390 = 0;
    wp::float32 var_391;
    wp::float32* var_392;
    wp::vec_t<2, wp::float32> var_393;
    wp::float32 var_394;
    const wp::int32 var_395 = 0;
    wp::float32 var_396;
    const wp::int32 var_397 = 1;
    wp::float32 var_398;
    const wp::float32 var_399 = 0.0;
    wp::float32 var_400;
    wp::vec_t<2, wp::float32> var_401;
    wp::vec_t<2, wp::float32> var_402;
    wp::vec_t<2, wp::float32> var_403;
    wp::vec_t<4, wp::float32>* var_404;
    wp::vec_t<4, wp::float32> var_405;
    wp::vec_t<4, wp::float32> var_406;
    const wp::int32 var_407 = 1;
    bool var_408;
    SceneParams_cc0d9e86* var_409;
    wp::vec_t<4, wp::float32> var_410;
    SceneParams_cc0d9e86 var_411;
    wp::vec_t<4, wp::float32> var_412;
    bool var_413;
    const wp::int32 var_414 = 0;
    wp::float32 var_415;
    bool var_416;
    const wp::int32 var_417 = 1;
    wp::float32 var_418;
    bool var_419;
    const wp::int32 var_420 = 0;
    wp::float32 var_421;
    bool var_422;
    const wp::int32 var_423 = 1;
    wp::float32 var_424;
    bool var_425;
    bool var_426;
    const wp::int32 var_427 = 0;
    wp::float32 var_428;
    const wp::float32 var_429 = 0.0;
    bool var_430;
    const wp::int32 var_431 = 0;
    wp::float32 var_432;
    wp::float32* var_433;
    bool var_434;
    wp::float32 var_435;
    const wp::int32 var_436 = 1;
    wp::float32 var_437;
    const wp::float32 var_438 = 0.0;
    bool var_439;
    const wp::int32 var_440 = 1;
    wp::float32 var_441;
    wp::float32* var_442;
    bool var_443;
    wp::float32 var_444;
    bool var_445;
    bool var_446;
    const wp::int32 var_447 = 0;
    wp::int32 var_448;
    //---------
    // forward
    // def g2p(                                                                               <L 316>
    // p = wp.tid()                                                                           <L 334>
    var_0 = builtin_tid1d();
    // if not within_grid(x[p], grid):                                                        <L 335>
    var_1 = wp::address(var_x, var_0);
    var_3 = wp::load(var_1);
    var_2 = within_grid_0(var_3, var_grid);
    var_4 = wp::unot(var_2);
    if (var_4) {
        // wp.atomic_min(bad_particle, 0, p)                                                  <L 336>
        var_6 = wp::atomic_min(var_bad_particle, var_5, var_0);
        // return                                                                             <L 337>
        return;
    }
    // s = scene_of[p]                                                                        <L 338>
    var_7 = wp::address(var_scene_of, var_0);
    var_9 = wp::load(var_7);
    var_8 = wp::copy(var_9);
    // xp = x[p]                                                                              <L 339>
    var_10 = wp::address(var_x, var_0);
    var_12 = wp::load(var_10);
    var_11 = wp::copy(var_12);
    // fx = grid_coord(xp, grid)                                                              <L 340>
    var_13 = grid_coord_0(var_11, var_grid);
    // wx = shape_weights(fx[0], SHAPE)                                                       <L 341>
    var_15 = wp::extract(var_13, var_14);
    var_17 = shape_weights_0(var_15, var_16);
    // wy = shape_weights(fx[1], SHAPE)                                                       <L 342>
    var_19 = wp::extract(var_13, var_18);
    var_20 = shape_weights_0(var_19, var_16);
    // gx = shape_grads(fx[0], SHAPE)                                                         <L 343>
    var_22 = wp::extract(var_13, var_21);
    var_23 = shape_grads_0(var_22, var_16);
    // gy = shape_grads(fx[1], SHAPE)                                                         <L 344>
    var_25 = wp::extract(var_13, var_24);
    var_26 = shape_grads_0(var_25, var_16);
    // bx = int(wx[0])                                                                        <L 345>
    var_28 = wp::extract(var_17, var_27);
    var_29 = wp::int(var_28);
    // by = int(wy[0])                                                                        <L 346>
    var_31 = wp::extract(var_20, var_30);
    var_32 = wp::int(var_31);
    // v_pic = wp.vec2(0.0, 0.0)                                                              <L 347>
    var_35 = wp::vec_t<2, wp::float32>(var_33, var_34);
    // dv = wp.vec2(0.0, 0.0)                                                                 <L 348>
    var_38 = wp::vec_t<2, wp::float32>(var_36, var_37);
    // vel_grad = wp.mat22(0.0, 0.0, 0.0, 0.0)                                                <L 349>
    var_43 = wp::mat_t<2, 2, wp::float32>(var_39, var_40, var_41, var_42);
    // b_mat = wp.mat22(0.0, 0.0, 0.0, 0.0)                                                   <L 350>
    var_48 = wp::mat_t<2, 2, wp::float32>(var_44, var_45, var_46, var_47);
    // for a in range(SUPPORT):                                                               <L 351>
    // for b in range(SUPPORT):                                                               <L 352>
    // w = wx[a + 1] * wy[b + 1]                                                              <L 353>
    var_52 = wp::add(var_49, var_51);
    var_53 = wp::extract(var_17, var_52);
    var_55 = wp::add(var_50, var_54);
    var_56 = wp::extract(var_20, var_55);
    var_57 = wp::mul(var_53, var_56);
    // grad = wp.vec2(gx[a] * wy[b + 1], wx[a + 1] * gy[b]) * grid.inv_dx                     <L 354>
    var_58 = wp::extract(var_23, var_49);
    var_60 = wp::add(var_50, var_59);
    var_61 = wp::extract(var_20, var_60);
    var_62 = wp::mul(var_58, var_61);
    var_64 = wp::add(var_49, var_63);
    var_65 = wp::extract(var_17, var_64);
    var_66 = wp::extract(var_26, var_50);
    var_67 = wp::mul(var_65, var_66);
    var_68 = wp::vec_t<2, wp::float32>(var_62, var_67);
    var_69 = &((var_grid).inv_dx);
    var_71 = wp::load(var_69);
    var_70 = wp::mul(var_68, var_71);
    // idx = node_index(s, bx + a, by + b, grid)                                              <L 355>
    var_72 = wp::add(var_29, var_49);
    var_73 = wp::add(var_32, var_50);
    var_74 = node_index_0(var_8, var_72, var_73, var_grid);
    // vi = grid_v[idx]                                                                       <L 356>
    var_75 = wp::address(var_grid_v, var_74);
    var_77 = wp::load(var_75);
    var_76 = wp::copy(var_77);
    // xi = wp.vec2(float(bx + a - grid.pad), float(by + b - grid.pad)) * grid.dx             <L 357>
    var_78 = wp::add(var_29, var_49);
    var_79 = &((var_grid).pad);
    var_81 = wp::load(var_79);
    var_80 = wp::sub(var_78, var_81);
    var_82 = wp::float(var_80);
    var_83 = wp::add(var_32, var_50);
    var_84 = &((var_grid).pad);
    var_86 = wp::load(var_84);
    var_85 = wp::sub(var_83, var_86);
    var_87 = wp::float(var_85);
    var_88 = wp::vec_t<2, wp::float32>(var_82, var_87);
    var_89 = &((var_grid).dx);
    var_91 = wp::load(var_89);
    var_90 = wp::mul(var_88, var_91);
    // v_pic = v_pic + w * vi                                                                 <L 358>
    var_92 = wp::mul(var_57, var_76);
    var_93 = wp::add(var_35, var_92);
    // dv = dv + w * (vi - grid_v_old[idx])                                                   <L 359>
    var_94 = wp::address(var_grid_v_old, var_74);
    var_96 = wp::load(var_94);
    var_95 = wp::sub(var_76, var_96);
    var_97 = wp::mul(var_57, var_95);
    var_98 = wp::add(var_38, var_97);
    // vel_grad = vel_grad + wp.outer(vi, grad)                                               <L 360>
    var_99 = wp::outer(var_76, var_70);
    var_100 = wp::add(var_43, var_99);
    // b_mat = b_mat + w * wp.outer(vi, xi - xp)                                              <L 361>
    var_101 = wp::sub(var_90, var_11);
    var_102 = wp::outer(var_76, var_101);
    var_103 = wp::mul(var_57, var_102);
    var_104 = wp::add(var_48, var_103);
    // w = wx[a + 1] * wy[b + 1]                                                              <L 353>
    var_107 = wp::add(var_49, var_106);
    var_108 = wp::extract(var_17, var_107);
    var_110 = wp::add(var_105, var_109);
    var_111 = wp::extract(var_20, var_110);
    var_112 = wp::mul(var_108, var_111);
    // grad = wp.vec2(gx[a] * wy[b + 1], wx[a + 1] * gy[b]) * grid.inv_dx                     <L 354>
    var_113 = wp::extract(var_23, var_49);
    var_115 = wp::add(var_105, var_114);
    var_116 = wp::extract(var_20, var_115);
    var_117 = wp::mul(var_113, var_116);
    var_119 = wp::add(var_49, var_118);
    var_120 = wp::extract(var_17, var_119);
    var_121 = wp::extract(var_26, var_105);
    var_122 = wp::mul(var_120, var_121);
    var_123 = wp::vec_t<2, wp::float32>(var_117, var_122);
    var_124 = &((var_grid).inv_dx);
    var_126 = wp::load(var_124);
    var_125 = wp::mul(var_123, var_126);
    // idx = node_index(s, bx + a, by + b, grid)                                              <L 355>
    var_127 = wp::add(var_29, var_49);
    var_128 = wp::add(var_32, var_105);
    var_129 = node_index_0(var_8, var_127, var_128, var_grid);
    // vi = grid_v[idx]                                                                       <L 356>
    var_130 = wp::address(var_grid_v, var_129);
    var_132 = wp::load(var_130);
    var_131 = wp::copy(var_132);
    // xi = wp.vec2(float(bx + a - grid.pad), float(by + b - grid.pad)) * grid.dx             <L 357>
    var_133 = wp::add(var_29, var_49);
    var_134 = &((var_grid).pad);
    var_136 = wp::load(var_134);
    var_135 = wp::sub(var_133, var_136);
    var_137 = wp::float(var_135);
    var_138 = wp::add(var_32, var_105);
    var_139 = &((var_grid).pad);
    var_141 = wp::load(var_139);
    var_140 = wp::sub(var_138, var_141);
    var_142 = wp::float(var_140);
    var_143 = wp::vec_t<2, wp::float32>(var_137, var_142);
    var_144 = &((var_grid).dx);
    var_146 = wp::load(var_144);
    var_145 = wp::mul(var_143, var_146);
    // v_pic = v_pic + w * vi                                                                 <L 358>
    var_147 = wp::mul(var_112, var_131);
    var_148 = wp::add(var_93, var_147);
    // dv = dv + w * (vi - grid_v_old[idx])                                                   <L 359>
    var_149 = wp::address(var_grid_v_old, var_129);
    var_151 = wp::load(var_149);
    var_150 = wp::sub(var_131, var_151);
    var_152 = wp::mul(var_112, var_150);
    var_153 = wp::add(var_98, var_152);
    // vel_grad = vel_grad + wp.outer(vi, grad)                                               <L 360>
    var_154 = wp::outer(var_131, var_125);
    var_155 = wp::add(var_100, var_154);
    // b_mat = b_mat + w * wp.outer(vi, xi - xp)                                              <L 361>
    var_156 = wp::sub(var_145, var_11);
    var_157 = wp::outer(var_131, var_156);
    var_158 = wp::mul(var_112, var_157);
    var_159 = wp::add(var_104, var_158);
    // for b in range(SUPPORT):                                                               <L 352>
    // w = wx[a + 1] * wy[b + 1]                                                              <L 353>
    var_163 = wp::add(var_160, var_162);
    var_164 = wp::extract(var_17, var_163);
    var_166 = wp::add(var_161, var_165);
    var_167 = wp::extract(var_20, var_166);
    var_168 = wp::mul(var_164, var_167);
    // grad = wp.vec2(gx[a] * wy[b + 1], wx[a + 1] * gy[b]) * grid.inv_dx                     <L 354>
    var_169 = wp::extract(var_23, var_160);
    var_171 = wp::add(var_161, var_170);
    var_172 = wp::extract(var_20, var_171);
    var_173 = wp::mul(var_169, var_172);
    var_175 = wp::add(var_160, var_174);
    var_176 = wp::extract(var_17, var_175);
    var_177 = wp::extract(var_26, var_161);
    var_178 = wp::mul(var_176, var_177);
    var_179 = wp::vec_t<2, wp::float32>(var_173, var_178);
    var_180 = &((var_grid).inv_dx);
    var_182 = wp::load(var_180);
    var_181 = wp::mul(var_179, var_182);
    // idx = node_index(s, bx + a, by + b, grid)                                              <L 355>
    var_183 = wp::add(var_29, var_160);
    var_184 = wp::add(var_32, var_161);
    var_185 = node_index_0(var_8, var_183, var_184, var_grid);
    // vi = grid_v[idx]                                                                       <L 356>
    var_186 = wp::address(var_grid_v, var_185);
    var_188 = wp::load(var_186);
    var_187 = wp::copy(var_188);
    // xi = wp.vec2(float(bx + a - grid.pad), float(by + b - grid.pad)) * grid.dx             <L 357>
    var_189 = wp::add(var_29, var_160);
    var_190 = &((var_grid).pad);
    var_192 = wp::load(var_190);
    var_191 = wp::sub(var_189, var_192);
    var_193 = wp::float(var_191);
    var_194 = wp::add(var_32, var_161);
    var_195 = &((var_grid).pad);
    var_197 = wp::load(var_195);
    var_196 = wp::sub(var_194, var_197);
    var_198 = wp::float(var_196);
    var_199 = wp::vec_t<2, wp::float32>(var_193, var_198);
    var_200 = &((var_grid).dx);
    var_202 = wp::load(var_200);
    var_201 = wp::mul(var_199, var_202);
    // v_pic = v_pic + w * vi                                                                 <L 358>
    var_203 = wp::mul(var_168, var_187);
    var_204 = wp::add(var_148, var_203);
    // dv = dv + w * (vi - grid_v_old[idx])                                                   <L 359>
    var_205 = wp::address(var_grid_v_old, var_185);
    var_207 = wp::load(var_205);
    var_206 = wp::sub(var_187, var_207);
    var_208 = wp::mul(var_168, var_206);
    var_209 = wp::add(var_153, var_208);
    // vel_grad = vel_grad + wp.outer(vi, grad)                                               <L 360>
    var_210 = wp::outer(var_187, var_181);
    var_211 = wp::add(var_155, var_210);
    // b_mat = b_mat + w * wp.outer(vi, xi - xp)                                              <L 361>
    var_212 = wp::sub(var_201, var_11);
    var_213 = wp::outer(var_187, var_212);
    var_214 = wp::mul(var_168, var_213);
    var_215 = wp::add(var_159, var_214);
    // w = wx[a + 1] * wy[b + 1]                                                              <L 353>
    var_218 = wp::add(var_160, var_217);
    var_219 = wp::extract(var_17, var_218);
    var_221 = wp::add(var_216, var_220);
    var_222 = wp::extract(var_20, var_221);
    var_223 = wp::mul(var_219, var_222);
    // grad = wp.vec2(gx[a] * wy[b + 1], wx[a + 1] * gy[b]) * grid.inv_dx                     <L 354>
    var_224 = wp::extract(var_23, var_160);
    var_226 = wp::add(var_216, var_225);
    var_227 = wp::extract(var_20, var_226);
    var_228 = wp::mul(var_224, var_227);
    var_230 = wp::add(var_160, var_229);
    var_231 = wp::extract(var_17, var_230);
    var_232 = wp::extract(var_26, var_216);
    var_233 = wp::mul(var_231, var_232);
    var_234 = wp::vec_t<2, wp::float32>(var_228, var_233);
    var_235 = &((var_grid).inv_dx);
    var_237 = wp::load(var_235);
    var_236 = wp::mul(var_234, var_237);
    // idx = node_index(s, bx + a, by + b, grid)                                              <L 355>
    var_238 = wp::add(var_29, var_160);
    var_239 = wp::add(var_32, var_216);
    var_240 = node_index_0(var_8, var_238, var_239, var_grid);
    // vi = grid_v[idx]                                                                       <L 356>
    var_241 = wp::address(var_grid_v, var_240);
    var_243 = wp::load(var_241);
    var_242 = wp::copy(var_243);
    // xi = wp.vec2(float(bx + a - grid.pad), float(by + b - grid.pad)) * grid.dx             <L 357>
    var_244 = wp::add(var_29, var_160);
    var_245 = &((var_grid).pad);
    var_247 = wp::load(var_245);
    var_246 = wp::sub(var_244, var_247);
    var_248 = wp::float(var_246);
    var_249 = wp::add(var_32, var_216);
    var_250 = &((var_grid).pad);
    var_252 = wp::load(var_250);
    var_251 = wp::sub(var_249, var_252);
    var_253 = wp::float(var_251);
    var_254 = wp::vec_t<2, wp::float32>(var_248, var_253);
    var_255 = &((var_grid).dx);
    var_257 = wp::load(var_255);
    var_256 = wp::mul(var_254, var_257);
    // v_pic = v_pic + w * vi                                                                 <L 358>
    var_258 = wp::mul(var_223, var_242);
    var_259 = wp::add(var_204, var_258);
    // dv = dv + w * (vi - grid_v_old[idx])                                                   <L 359>
    var_260 = wp::address(var_grid_v_old, var_240);
    var_262 = wp::load(var_260);
    var_261 = wp::sub(var_242, var_262);
    var_263 = wp::mul(var_223, var_261);
    var_264 = wp::add(var_209, var_263);
    // vel_grad = vel_grad + wp.outer(vi, grad)                                               <L 360>
    var_265 = wp::outer(var_242, var_236);
    var_266 = wp::add(var_211, var_265);
    // b_mat = b_mat + w * wp.outer(vi, xi - xp)                                              <L 361>
    var_267 = wp::sub(var_256, var_11);
    var_268 = wp::outer(var_242, var_267);
    var_269 = wp::mul(var_223, var_268);
    var_270 = wp::add(var_215, var_269);
    // if apic == 1:                                                                          <L 362>
    var_272 = (var_apic == var_271);
    if (var_272) {
        // d_inv = 4.0 * grid.inv_dx * grid.inv_dx                                            <L 364>
        var_274 = &((var_grid).inv_dx);
        var_276 = wp::load(var_274);
        var_275 = wp::mul(var_273, var_276);
        var_277 = &((var_grid).inv_dx);
        var_279 = wp::load(var_277);
        var_278 = wp::mul(var_275, var_279);
        // if SHAPE == LINEAR:                                                                <L 365>
        var_281 = (var_16 == var_280);
        if (var_281) {
            // d_inv = 3.0 * grid.inv_dx * grid.inv_dx                                        <L 366>
            var_283 = &((var_grid).inv_dx);
            var_285 = wp::load(var_283);
            var_284 = wp::mul(var_282, var_285);
            var_286 = &((var_grid).inv_dx);
            var_288 = wp::load(var_286);
            var_287 = wp::mul(var_284, var_288);
        }
        var_289 = wp::where(var_281, var_287, var_278);
        // affine[p] = b_mat * d_inv                                                          <L 367>
        var_290 = wp::mul(var_270, var_289);
        wp::array_store(var_affine, var_0, var_290);
        // v[p] = v_pic                                                                       <L 368>
        wp::array_store(var_v, var_0, var_259);
    }
    if (!var_272) {
        // v[p] = flip_ratio * (v[p] + dv) + (1.0 - flip_ratio) * v_pic                       <L 370>
        var_291 = wp::address(var_v, var_0);
        var_293 = wp::load(var_291);
        var_292 = wp::add(var_293, var_264);
        var_294 = wp::mul(var_flip_ratio, var_292);
        var_296 = wp::sub(var_295, var_flip_ratio);
        var_297 = wp::mul(var_296, var_259);
        var_298 = wp::add(var_294, var_297);
        wp::array_store(var_v, var_0, var_298);
    }
    // x_new = xp + dt * v_pic                                                                <L 371>
    var_299 = wp::mul(var_dt, var_259);
    var_300 = wp::add(var_11, var_299);
    // slack = 0.5 * grid.dx                                                                  <L 374>
    var_302 = &((var_grid).dx);
    var_304 = wp::load(var_302);
    var_303 = wp::mul(var_301, var_304);
    // vp = v[p]                                                                              <L 375>
    var_305 = wp::address(var_v, var_0);
    var_307 = wp::load(var_305);
    var_306 = wp::copy(var_307);
    // if x_new[0] < 0.0 and x_new[0] > -slack:                                               <L 376>
    var_310 = wp::extract(var_300, var_309);
    var_312 = (var_310 < var_311);
    var_308 = var_312;
    if (var_308) {
        var_314 = wp::extract(var_300, var_313);
        var_315 = wp::neg(var_303);
        var_316 = (var_314 > var_315);
        var_308 = var_308 && var_316;
    }
    if (var_308) {
        // x_new = wp.vec2(0.0, x_new[1])                                                     <L 377>
        var_319 = wp::extract(var_300, var_318);
        var_320 = wp::vec_t<2, wp::float32>(var_317, var_319);
        // vp = wp.vec2(wp.max(vp[0], 0.0), vp[1])                                            <L 378>
        var_322 = wp::extract(var_306, var_321);
        var_324 = wp::max(var_322, var_323);
        var_326 = wp::extract(var_306, var_325);
        var_327 = wp::vec_t<2, wp::float32>(var_324, var_326);
    }
    var_328 = wp::where(var_308, var_320, var_300);
    var_329 = wp::where(var_308, var_327, var_306);
    // if x_new[0] > grid.length_x and x_new[0] < grid.length_x + slack:                      <L 379>
    var_332 = wp::extract(var_328, var_331);
    var_333 = &((var_grid).length_x);
    var_335 = wp::load(var_333);
    var_334 = (var_332 > var_335);
    var_330 = var_334;
    if (var_330) {
        var_337 = wp::extract(var_328, var_336);
        var_338 = &((var_grid).length_x);
        var_340 = wp::load(var_338);
        var_339 = wp::add(var_340, var_303);
        var_341 = (var_337 < var_339);
        var_330 = var_330 && var_341;
    }
    if (var_330) {
        // x_new = wp.vec2(grid.length_x, x_new[1])                                           <L 380>
        var_342 = &((var_grid).length_x);
        var_344 = wp::extract(var_328, var_343);
        var_346 = wp::load(var_342);
        var_345 = wp::vec_t<2, wp::float32>(var_346, var_344);
        // vp = wp.vec2(wp.min(vp[0], 0.0), vp[1])                                            <L 381>
        var_348 = wp::extract(var_329, var_347);
        var_350 = wp::min(var_348, var_349);
        var_352 = wp::extract(var_329, var_351);
        var_353 = wp::vec_t<2, wp::float32>(var_350, var_352);
    }
    var_354 = wp::where(var_330, var_345, var_328);
    var_355 = wp::where(var_330, var_353, var_329);
    // if x_new[1] < 0.0 and x_new[1] > -slack:                                               <L 382>
    var_358 = wp::extract(var_354, var_357);
    var_360 = (var_358 < var_359);
    var_356 = var_360;
    if (var_356) {
        var_362 = wp::extract(var_354, var_361);
        var_363 = wp::neg(var_303);
        var_364 = (var_362 > var_363);
        var_356 = var_356 && var_364;
    }
    if (var_356) {
        // x_new = wp.vec2(x_new[0], 0.0)                                                     <L 383>
        var_366 = wp::extract(var_354, var_365);
        var_368 = wp::vec_t<2, wp::float32>(var_366, var_367);
        // vp = wp.vec2(vp[0], wp.max(vp[1], 0.0))                                            <L 384>
        var_370 = wp::extract(var_355, var_369);
        var_372 = wp::extract(var_355, var_371);
        var_374 = wp::max(var_372, var_373);
        var_375 = wp::vec_t<2, wp::float32>(var_370, var_374);
    }
    var_376 = wp::where(var_356, var_368, var_354);
    var_377 = wp::where(var_356, var_375, var_355);
    // if x_new[1] > grid.length_y and x_new[1] < grid.length_y + slack:                      <L 385>
    var_380 = wp::extract(var_376, var_379);
    var_381 = &((var_grid).length_y);
    var_383 = wp::load(var_381);
    var_382 = (var_380 > var_383);
    var_378 = var_382;
    if (var_378) {
        var_385 = wp::extract(var_376, var_384);
        var_386 = &((var_grid).length_y);
        var_388 = wp::load(var_386);
        var_387 = wp::add(var_388, var_303);
        var_389 = (var_385 < var_387);
        var_378 = var_378 && var_389;
    }
    if (var_378) {
        // x_new = wp.vec2(x_new[0], grid.length_y)                                           <L 386>
        var_391 = wp::extract(var_376, var_390);
        var_392 = &((var_grid).length_y);
        var_394 = wp::load(var_392);
        var_393 = wp::vec_t<2, wp::float32>(var_391, var_394);
        // vp = wp.vec2(vp[0], wp.min(vp[1], 0.0))                                            <L 387>
        var_396 = wp::extract(var_377, var_395);
        var_398 = wp::extract(var_377, var_397);
        var_400 = wp::min(var_398, var_399);
        var_401 = wp::vec_t<2, wp::float32>(var_396, var_400);
    }
    var_402 = wp::where(var_378, var_393, var_376);
    var_403 = wp::where(var_378, var_401, var_377);
    // v[p] = vp                                                                              <L 388>
    wp::array_store(var_v, var_0, var_403);
    // x[p] = x_new                                                                           <L 389>
    wp::array_store(var_x, var_0, var_402);
    // new_sig = stress[p]                                                                    <L 390>
    var_404 = wp::address(var_stress, var_0);
    var_406 = wp::load(var_404);
    var_405 = wp::copy(var_406);
    // if with_stress == 1:                                                                   <L 391>
    var_408 = (var_with_stress == var_407);
    if (var_408) {
        // new_sig = constitutive_update(p, vel_grad, dt, scenes[s], stress, volume)          <L 392>
        var_409 = wp::address(var_scenes, var_8);
        var_411 = wp::load(var_409);
        var_410 = particle_kernels__locals__constitutive_update_0(var_0, var_266, var_dt, var_411, var_stress, var_volume);
    }
    var_412 = wp::where(var_408, var_410, var_405);
    // finite = wp.isfinite(x_new[0]) and wp.isfinite(x_new[1]) and wp.isfinite(new_sig[0]) and wp.isfinite(new_sig[1])       <L 394>
    var_415 = wp::extract(var_402, var_414);
    var_416 = wp::isfinite(var_415);
    var_413 = var_416;
    if (var_413) {
        var_418 = wp::extract(var_402, var_417);
        var_419 = wp::isfinite(var_418);
        var_413 = var_413 && var_419;
    }
    if (var_413) {
        var_421 = wp::extract(var_412, var_420);
        var_422 = wp::isfinite(var_421);
        var_413 = var_413 && var_422;
    }
    if (var_413) {
        var_424 = wp::extract(var_412, var_423);
        var_425 = wp::isfinite(var_424);
        var_413 = var_413 && var_425;
    }
    // inside = x_new[0] >= 0.0 and x_new[0] <= grid.length_x and x_new[1] >= 0.0 and x_new[1] <= grid.length_y       <L 395>
    var_428 = wp::extract(var_402, var_427);
    var_430 = (var_428 >= var_429);
    var_426 = var_430;
    if (var_426) {
        var_432 = wp::extract(var_402, var_431);
        var_433 = &((var_grid).length_x);
        var_435 = wp::load(var_433);
        var_434 = (var_432 <= var_435);
        var_426 = var_426 && var_434;
    }
    if (var_426) {
        var_437 = wp::extract(var_402, var_436);
        var_439 = (var_437 >= var_438);
        var_426 = var_426 && var_439;
    }
    if (var_426) {
        var_441 = wp::extract(var_402, var_440);
        var_442 = &((var_grid).length_y);
        var_444 = wp::load(var_442);
        var_443 = (var_441 <= var_444);
        var_426 = var_426 && var_443;
    }
    // if not (finite and inside):                                                            <L 396>
    var_445 = var_413;
    if (var_445) {
        var_445 = var_445 && var_426;
    }
    var_446 = wp::unot(var_445);
    if (var_446) {
        // wp.atomic_min(bad_particle, 0, p)                                                  <L 397>
        var_448 = wp::atomic_min(var_bad_particle, var_447, var_0);
    }
}



template <bool wp_linear_contiguous>
static void particle_kernels__locals__g2p_26a1a98d_cpu_kernel_backward(
    wp::launch_bounds_t<1> dim,
    size_t task_index,
    wp_args_particle_kernels__locals__g2p_26a1a98d *_wp_args,
    wp_args_particle_kernels__locals__g2p_26a1a98d *_wp_adj_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;
    wp_args_particle_kernels__locals__g2p_26a1a98d wp_contiguous_args;
    wp_args_particle_kernels__locals__g2p_26a1a98d wp_contiguous_adj_args;
    if constexpr (wp_linear_contiguous)
    {
        wp_contiguous_args = *_wp_args;
        wp_contiguous_adj_args = *_wp_adj_args;
        wp_contiguous_args.scenes.strides[0] = sizeof(SceneParams_cc0d9e86);
        wp_contiguous_adj_args.scenes.strides[0] = sizeof(SceneParams_cc0d9e86);
        wp_contiguous_args.scene_of.strides[0] = sizeof(wp::int32);
        wp_contiguous_adj_args.scene_of.strides[0] = sizeof(wp::int32);
        wp_contiguous_args.grid_v_old.strides[0] = sizeof(wp::vec_t<2, wp::float32>);
        wp_contiguous_adj_args.grid_v_old.strides[0] = sizeof(wp::vec_t<2, wp::float32>);
        wp_contiguous_args.grid_v.strides[0] = sizeof(wp::vec_t<2, wp::float32>);
        wp_contiguous_adj_args.grid_v.strides[0] = sizeof(wp::vec_t<2, wp::float32>);
        wp_contiguous_args.x.strides[0] = sizeof(wp::vec_t<2, wp::float32>);
        wp_contiguous_adj_args.x.strides[0] = sizeof(wp::vec_t<2, wp::float32>);
        wp_contiguous_args.v.strides[0] = sizeof(wp::vec_t<2, wp::float32>);
        wp_contiguous_adj_args.v.strides[0] = sizeof(wp::vec_t<2, wp::float32>);
        wp_contiguous_args.affine.strides[0] = sizeof(wp::mat_t<2, 2, wp::float32>);
        wp_contiguous_adj_args.affine.strides[0] = sizeof(wp::mat_t<2, 2, wp::float32>);
        wp_contiguous_args.stress.strides[0] = sizeof(wp::vec_t<4, wp::float32>);
        wp_contiguous_adj_args.stress.strides[0] = sizeof(wp::vec_t<4, wp::float32>);
        wp_contiguous_args.volume.strides[0] = sizeof(wp::float32);
        wp_contiguous_adj_args.volume.strides[0] = sizeof(wp::float32);
        wp_contiguous_args.bad_particle.strides[0] = sizeof(wp::int32);
        wp_contiguous_adj_args.bad_particle.strides[0] = sizeof(wp::int32);
        _wp_args = &wp_contiguous_args;
        _wp_adj_args = &wp_contiguous_adj_args;
    }
    //---------
    // argument vars
    GridSpec_2badfcc9 var_grid = _wp_args->grid;
    wp::array_t<SceneParams_cc0d9e86> var_scenes = _wp_args->scenes;
    wp::array_t<wp::int32> var_scene_of = _wp_args->scene_of;
    wp::float32 var_dt = _wp_args->dt;
    wp::float32 var_flip_ratio = _wp_args->flip_ratio;
    wp::int32 var_apic = _wp_args->apic;
    wp::int32 var_with_stress = _wp_args->with_stress;
    wp::array_t<wp::vec_t<2, wp::float32>> var_grid_v_old = _wp_args->grid_v_old;
    wp::array_t<wp::vec_t<2, wp::float32>> var_grid_v = _wp_args->grid_v;
    wp::array_t<wp::vec_t<2, wp::float32>> var_x = _wp_args->x;
    wp::array_t<wp::vec_t<2, wp::float32>> var_v = _wp_args->v;
    wp::array_t<wp::mat_t<2, 2, wp::float32>> var_affine = _wp_args->affine;
    wp::array_t<wp::vec_t<4, wp::float32>> var_stress = _wp_args->stress;
    wp::array_t<wp::float32> var_volume = _wp_args->volume;
    wp::array_t<wp::int32> var_bad_particle = _wp_args->bad_particle;
    GridSpec_2badfcc9 adj_grid = _wp_adj_args->grid;
    wp::array_t<SceneParams_cc0d9e86> adj_scenes = _wp_adj_args->scenes;
    wp::array_t<wp::int32> adj_scene_of = _wp_adj_args->scene_of;
    wp::float32 adj_dt = _wp_adj_args->dt;
    wp::float32 adj_flip_ratio = _wp_adj_args->flip_ratio;
    wp::int32 adj_apic = _wp_adj_args->apic;
    wp::int32 adj_with_stress = _wp_adj_args->with_stress;
    wp::array_t<wp::vec_t<2, wp::float32>> adj_grid_v_old = _wp_adj_args->grid_v_old;
    wp::array_t<wp::vec_t<2, wp::float32>> adj_grid_v = _wp_adj_args->grid_v;
    wp::array_t<wp::vec_t<2, wp::float32>> adj_x = _wp_adj_args->x;
    wp::array_t<wp::vec_t<2, wp::float32>> adj_v = _wp_adj_args->v;
    wp::array_t<wp::mat_t<2, 2, wp::float32>> adj_affine = _wp_adj_args->affine;
    wp::array_t<wp::vec_t<4, wp::float32>> adj_stress = _wp_adj_args->stress;
    wp::array_t<wp::float32> adj_volume = _wp_adj_args->volume;
    wp::array_t<wp::int32> adj_bad_particle = _wp_adj_args->bad_particle;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::vec_t<2, wp::float32>* var_1;
    bool var_2;
    wp::vec_t<2, wp::float32> var_3;
    bool var_4;
    const wp::int32 var_5 = 0;
    wp::int32 var_6;
    wp::int32* var_7;
    wp::int32 var_8;
    wp::int32 var_9;
    wp::vec_t<2, wp::float32>* var_10;
    wp::vec_t<2, wp::float32> var_11;
    wp::vec_t<2, wp::float32> var_12;
    wp::vec_t<2, wp::float32> var_13;
    const wp::int32 var_14 = 0;
    wp::float32 var_15;
    const wp::int32 var_16 = 0;
    wp::vec_t<4, wp::float32> var_17;
    const wp::int32 var_18 = 1;
    wp::float32 var_19;
    wp::vec_t<4, wp::float32> var_20;
    const wp::int32 var_21 = 0;
    wp::float32 var_22;
    wp::vec_t<3, wp::float32> var_23;
    const wp::int32 var_24 = 1;
    wp::float32 var_25;
    wp::vec_t<3, wp::float32> var_26;
    const wp::int32 var_27 = 0;
    wp::float32 var_28;
    wp::int32 var_29;
    const wp::int32 var_30 = 0;
    wp::float32 var_31;
    wp::int32 var_32;
    const wp::float32 var_33 = 0.0;
    const wp::float32 var_34 = 0.0;
    wp::vec_t<2, wp::float32> var_35;
    const wp::float32 var_36 = 0.0;
    const wp::float32 var_37 = 0.0;
    wp::vec_t<2, wp::float32> var_38;
    const wp::float32 var_39 = 0.0;
    const wp::float32 var_40 = 0.0;
    const wp::float32 var_41 = 0.0;
    const wp::float32 var_42 = 0.0;
    wp::mat_t<2, 2, wp::float32> var_43;
    const wp::float32 var_44 = 0.0;
    const wp::float32 var_45 = 0.0;
    const wp::float32 var_46 = 0.0;
    const wp::float32 var_47 = 0.0;
    wp::mat_t<2, 2, wp::float32> var_48;
    const wp::int32 var_49 = 0;
    const wp::int32 var_50 = 0;
    const wp::int32 var_51 = 1;
    wp::int32 var_52;
    wp::float32 var_53;
    const wp::int32 var_54 = 1;
    wp::int32 var_55;
    wp::float32 var_56;
    wp::float32 var_57;
    wp::float32 var_58;
    const wp::int32 var_59 = 1;
    wp::int32 var_60;
    wp::float32 var_61;
    wp::float32 var_62;
    const wp::int32 var_63 = 1;
    wp::int32 var_64;
    wp::float32 var_65;
    wp::float32 var_66;
    wp::float32 var_67;
    wp::vec_t<2, wp::float32> var_68;
    wp::float32* var_69;
    wp::vec_t<2, wp::float32> var_70;
    wp::float32 var_71;
    wp::int32 var_72;
    wp::int32 var_73;
    wp::int32 var_74;
    wp::vec_t<2, wp::float32>* var_75;
    wp::vec_t<2, wp::float32> var_76;
    wp::vec_t<2, wp::float32> var_77;
    wp::int32 var_78;
    wp::int32* var_79;
    wp::int32 var_80;
    wp::int32 var_81;
    wp::float32 var_82;
    wp::int32 var_83;
    wp::int32* var_84;
    wp::int32 var_85;
    wp::int32 var_86;
    wp::float32 var_87;
    wp::vec_t<2, wp::float32> var_88;
    wp::float32* var_89;
    wp::vec_t<2, wp::float32> var_90;
    wp::float32 var_91;
    wp::vec_t<2, wp::float32> var_92;
    wp::vec_t<2, wp::float32> var_93;
    wp::vec_t<2, wp::float32>* var_94;
    wp::vec_t<2, wp::float32> var_95;
    wp::vec_t<2, wp::float32> var_96;
    wp::vec_t<2, wp::float32> var_97;
    wp::vec_t<2, wp::float32> var_98;
    wp::mat_t<2, 2, wp::float32> var_99;
    wp::mat_t<2, 2, wp::float32> var_100;
    wp::vec_t<2, wp::float32> var_101;
    wp::mat_t<2, 2, wp::float32> var_102;
    wp::mat_t<2, 2, wp::float32> var_103;
    wp::mat_t<2, 2, wp::float32> var_104;
    const wp::int32 var_105 = 1;
    const wp::int32 var_106 = 1;
    wp::int32 var_107;
    wp::float32 var_108;
    const wp::int32 var_109 = 1;
    wp::int32 var_110;
    wp::float32 var_111;
    wp::float32 var_112;
    wp::float32 var_113;
    const wp::int32 var_114 = 1;
    wp::int32 var_115;
    wp::float32 var_116;
    wp::float32 var_117;
    const wp::int32 var_118 = 1;
    wp::int32 var_119;
    wp::float32 var_120;
    wp::float32 var_121;
    wp::float32 var_122;
    wp::vec_t<2, wp::float32> var_123;
    wp::float32* var_124;
    wp::vec_t<2, wp::float32> var_125;
    wp::float32 var_126;
    wp::int32 var_127;
    wp::int32 var_128;
    wp::int32 var_129;
    wp::vec_t<2, wp::float32>* var_130;
    wp::vec_t<2, wp::float32> var_131;
    wp::vec_t<2, wp::float32> var_132;
    wp::int32 var_133;
    wp::int32* var_134;
    wp::int32 var_135;
    wp::int32 var_136;
    wp::float32 var_137;
    wp::int32 var_138;
    wp::int32* var_139;
    wp::int32 var_140;
    wp::int32 var_141;
    wp::float32 var_142;
    wp::vec_t<2, wp::float32> var_143;
    wp::float32* var_144;
    wp::vec_t<2, wp::float32> var_145;
    wp::float32 var_146;
    wp::vec_t<2, wp::float32> var_147;
    wp::vec_t<2, wp::float32> var_148;
    wp::vec_t<2, wp::float32>* var_149;
    wp::vec_t<2, wp::float32> var_150;
    wp::vec_t<2, wp::float32> var_151;
    wp::vec_t<2, wp::float32> var_152;
    wp::vec_t<2, wp::float32> var_153;
    wp::mat_t<2, 2, wp::float32> var_154;
    wp::mat_t<2, 2, wp::float32> var_155;
    wp::vec_t<2, wp::float32> var_156;
    wp::mat_t<2, 2, wp::float32> var_157;
    wp::mat_t<2, 2, wp::float32> var_158;
    wp::mat_t<2, 2, wp::float32> var_159;
    const wp::int32 var_160 = 1;
    const wp::int32 var_161 = 0;
    const wp::int32 var_162 = 1;
    wp::int32 var_163;
    wp::float32 var_164;
    const wp::int32 var_165 = 1;
    wp::int32 var_166;
    wp::float32 var_167;
    wp::float32 var_168;
    wp::float32 var_169;
    const wp::int32 var_170 = 1;
    wp::int32 var_171;
    wp::float32 var_172;
    wp::float32 var_173;
    const wp::int32 var_174 = 1;
    wp::int32 var_175;
    wp::float32 var_176;
    wp::float32 var_177;
    wp::float32 var_178;
    wp::vec_t<2, wp::float32> var_179;
    wp::float32* var_180;
    wp::vec_t<2, wp::float32> var_181;
    wp::float32 var_182;
    wp::int32 var_183;
    wp::int32 var_184;
    wp::int32 var_185;
    wp::vec_t<2, wp::float32>* var_186;
    wp::vec_t<2, wp::float32> var_187;
    wp::vec_t<2, wp::float32> var_188;
    wp::int32 var_189;
    wp::int32* var_190;
    wp::int32 var_191;
    wp::int32 var_192;
    wp::float32 var_193;
    wp::int32 var_194;
    wp::int32* var_195;
    wp::int32 var_196;
    wp::int32 var_197;
    wp::float32 var_198;
    wp::vec_t<2, wp::float32> var_199;
    wp::float32* var_200;
    wp::vec_t<2, wp::float32> var_201;
    wp::float32 var_202;
    wp::vec_t<2, wp::float32> var_203;
    wp::vec_t<2, wp::float32> var_204;
    wp::vec_t<2, wp::float32>* var_205;
    wp::vec_t<2, wp::float32> var_206;
    wp::vec_t<2, wp::float32> var_207;
    wp::vec_t<2, wp::float32> var_208;
    wp::vec_t<2, wp::float32> var_209;
    wp::mat_t<2, 2, wp::float32> var_210;
    wp::mat_t<2, 2, wp::float32> var_211;
    wp::vec_t<2, wp::float32> var_212;
    wp::mat_t<2, 2, wp::float32> var_213;
    wp::mat_t<2, 2, wp::float32> var_214;
    wp::mat_t<2, 2, wp::float32> var_215;
    const wp::int32 var_216 = 1;
    const wp::int32 var_217 = 1;
    wp::int32 var_218;
    wp::float32 var_219;
    const wp::int32 var_220 = 1;
    wp::int32 var_221;
    wp::float32 var_222;
    wp::float32 var_223;
    wp::float32 var_224;
    const wp::int32 var_225 = 1;
    wp::int32 var_226;
    wp::float32 var_227;
    wp::float32 var_228;
    const wp::int32 var_229 = 1;
    wp::int32 var_230;
    wp::float32 var_231;
    wp::float32 var_232;
    wp::float32 var_233;
    wp::vec_t<2, wp::float32> var_234;
    wp::float32* var_235;
    wp::vec_t<2, wp::float32> var_236;
    wp::float32 var_237;
    wp::int32 var_238;
    wp::int32 var_239;
    wp::int32 var_240;
    wp::vec_t<2, wp::float32>* var_241;
    wp::vec_t<2, wp::float32> var_242;
    wp::vec_t<2, wp::float32> var_243;
    wp::int32 var_244;
    wp::int32* var_245;
    wp::int32 var_246;
    wp::int32 var_247;
    wp::float32 var_248;
    wp::int32 var_249;
    wp::int32* var_250;
    wp::int32 var_251;
    wp::int32 var_252;
    wp::float32 var_253;
    wp::vec_t<2, wp::float32> var_254;
    wp::float32* var_255;
    wp::vec_t<2, wp::float32> var_256;
    wp::float32 var_257;
    wp::vec_t<2, wp::float32> var_258;
    wp::vec_t<2, wp::float32> var_259;
    wp::vec_t<2, wp::float32>* var_260;
    wp::vec_t<2, wp::float32> var_261;
    wp::vec_t<2, wp::float32> var_262;
    wp::vec_t<2, wp::float32> var_263;
    wp::vec_t<2, wp::float32> var_264;
    wp::mat_t<2, 2, wp::float32> var_265;
    wp::mat_t<2, 2, wp::float32> var_266;
    wp::vec_t<2, wp::float32> var_267;
    wp::mat_t<2, 2, wp::float32> var_268;
    wp::mat_t<2, 2, wp::float32> var_269;
    wp::mat_t<2, 2, wp::float32> var_270;
    const wp::int32 var_271 = 1;
    bool var_272;
    const wp::float32 var_273 = 4.0;
    wp::float32* var_274;
    wp::float32 var_275;
    wp::float32 var_276;
    wp::float32* var_277;
    wp::float32 var_278;
    wp::float32 var_279;
    const wp::int32 var_280 = 0;
    bool var_281;
    const wp::float32 var_282 = 3.0;
    wp::float32* var_283;
    wp::float32 var_284;
    wp::float32 var_285;
    wp::float32* var_286;
    wp::float32 var_287;
    wp::float32 var_288;
    wp::float32 var_289;
    wp::mat_t<2, 2, wp::float32> var_290;
    wp::vec_t<2, wp::float32>* var_291;
    wp::vec_t<2, wp::float32> var_292;
    wp::vec_t<2, wp::float32> var_293;
    wp::vec_t<2, wp::float32> var_294;
    const wp::float32 var_295 = 1.0;
    wp::float32 var_296;
    wp::vec_t<2, wp::float32> var_297;
    wp::vec_t<2, wp::float32> var_298;
    wp::vec_t<2, wp::float32> var_299;
    wp::vec_t<2, wp::float32> var_300;
    const wp::float32 var_301 = 0.5;
    wp::float32* var_302;
    wp::float32 var_303;
    wp::float32 var_304;
    wp::vec_t<2, wp::float32>* var_305;
    wp::vec_t<2, wp::float32> var_306;
    wp::vec_t<2, wp::float32> var_307;
    bool var_308;
    const wp::int32 var_309 = 0;
    wp::float32 var_310;
    const wp::float32 var_311 = 0.0;
    bool var_312;
    const wp::int32 var_313 = 0;
    wp::float32 var_314;
    wp::float32 var_315;
    bool var_316;
    const wp::float32 var_317 = 0.0;
    const wp::int32 var_318 = 1;
    wp::float32 var_319;
    wp::vec_t<2, wp::float32> var_320;
    const wp::int32 var_321 = 0;
    wp::float32 var_322;
    const wp::float32 var_323 = 0.0;
    wp::float32 var_324;
    const wp::int32 var_325 = 1;
    wp::float32 var_326;
    wp::vec_t<2, wp::float32> var_327;
    wp::vec_t<2, wp::float32> var_328;
    wp::vec_t<2, wp::float32> var_329;
    bool var_330;
    const wp::int32 var_331 = 0;
    wp::float32 var_332;
    wp::float32* var_333;
    bool var_334;
    wp::float32 var_335;
    const wp::int32 var_336 = 0;
    wp::float32 var_337;
    wp::float32* var_338;
    wp::float32 var_339;
    wp::float32 var_340;
    bool var_341;
    wp::float32* var_342;
    const wp::int32 var_343 = 1;
    wp::float32 var_344;
    wp::vec_t<2, wp::float32> var_345;
    wp::float32 var_346;
    const wp::int32 var_347 = 0;
    wp::float32 var_348;
    const wp::float32 var_349 = 0.0;
    wp::float32 var_350;
    const wp::int32 var_351 = 1;
    wp::float32 var_352;
    wp::vec_t<2, wp::float32> var_353;
    wp::vec_t<2, wp::float32> var_354;
    wp::vec_t<2, wp::float32> var_355;
    bool var_356;
    const wp::int32 var_357 = 1;
    wp::float32 var_358;
    const wp::float32 var_359 = 0.0;
    bool var_360;
    const wp::int32 var_361 = 1;
    wp::float32 var_362;
    wp::float32 var_363;
    bool var_364;
    const wp::int32 var_365 = 0;
    wp::float32 var_366;
    const wp::float32 var_367 = 0.0;
    wp::vec_t<2, wp::float32> var_368;
    const wp::int32 var_369 = 0;
    wp::float32 var_370;
    const wp::int32 var_371 = 1;
    wp::float32 var_372;
    const wp::float32 var_373 = 0.0;
    wp::float32 var_374;
    wp::vec_t<2, wp::float32> var_375;
    wp::vec_t<2, wp::float32> var_376;
    wp::vec_t<2, wp::float32> var_377;
    bool var_378;
    const wp::int32 var_379 = 1;
    wp::float32 var_380;
    wp::float32* var_381;
    bool var_382;
    wp::float32 var_383;
    const wp::int32 var_384 = 1;
    wp::float32 var_385;
    wp::float32* var_386;
    wp::float32 var_387;
    wp::float32 var_388;
    bool var_389;
    const wp::int32 var_390 = 0;
    wp::float32 var_391;
    wp::float32* var_392;
    wp::vec_t<2, wp::float32> var_393;
    wp::float32 var_394;
    const wp::int32 var_395 = 0;
    wp::float32 var_396;
    const wp::int32 var_397 = 1;
    wp::float32 var_398;
    const wp::float32 var_399 = 0.0;
    wp::float32 var_400;
    wp::vec_t<2, wp::float32> var_401;
    wp::vec_t<2, wp::float32> var_402;
    wp::vec_t<2, wp::float32> var_403;
    wp::vec_t<4, wp::float32>* var_404;
    wp::vec_t<4, wp::float32> var_405;
    wp::vec_t<4, wp::float32> var_406;
    const wp::int32 var_407 = 1;
    bool var_408;
    SceneParams_cc0d9e86* var_409;
    wp::vec_t<4, wp::float32> var_410;
    SceneParams_cc0d9e86 var_411;
    wp::vec_t<4, wp::float32> var_412;
    bool var_413;
    const wp::int32 var_414 = 0;
    wp::float32 var_415;
    bool var_416;
    const wp::int32 var_417 = 1;
    wp::float32 var_418;
    bool var_419;
    const wp::int32 var_420 = 0;
    wp::float32 var_421;
    bool var_422;
    const wp::int32 var_423 = 1;
    wp::float32 var_424;
    bool var_425;
    bool var_426;
    const wp::int32 var_427 = 0;
    wp::float32 var_428;
    const wp::float32 var_429 = 0.0;
    bool var_430;
    const wp::int32 var_431 = 0;
    wp::float32 var_432;
    wp::float32* var_433;
    bool var_434;
    wp::float32 var_435;
    const wp::int32 var_436 = 1;
    wp::float32 var_437;
    const wp::float32 var_438 = 0.0;
    bool var_439;
    const wp::int32 var_440 = 1;
    wp::float32 var_441;
    wp::float32* var_442;
    bool var_443;
    wp::float32 var_444;
    bool var_445;
    bool var_446;
    const wp::int32 var_447 = 0;
    wp::int32 var_448;
    //---------
    // dual vars
    wp::int32 adj_0 = {};
    wp::vec_t<2, wp::float32> adj_1 = {};
    bool adj_2 = {};
    wp::vec_t<2, wp::float32> adj_3 = {};
    bool adj_4 = {};
    wp::int32 adj_5 = {};
    wp::int32 adj_6 = {};
    wp::int32 adj_7 = {};
    wp::int32 adj_8 = {};
    wp::int32 adj_9 = {};
    wp::vec_t<2, wp::float32> adj_10 = {};
    wp::vec_t<2, wp::float32> adj_11 = {};
    wp::vec_t<2, wp::float32> adj_12 = {};
    wp::vec_t<2, wp::float32> adj_13 = {};
    wp::int32 adj_14 = {};
    wp::float32 adj_15 = {};
    wp::int32 adj_16 = {};
    wp::vec_t<4, wp::float32> adj_17 = {};
    wp::int32 adj_18 = {};
    wp::float32 adj_19 = {};
    wp::vec_t<4, wp::float32> adj_20 = {};
    wp::int32 adj_21 = {};
    wp::float32 adj_22 = {};
    wp::vec_t<3, wp::float32> adj_23 = {};
    wp::int32 adj_24 = {};
    wp::float32 adj_25 = {};
    wp::vec_t<3, wp::float32> adj_26 = {};
    wp::int32 adj_27 = {};
    wp::float32 adj_28 = {};
    wp::int32 adj_29 = {};
    wp::int32 adj_30 = {};
    wp::float32 adj_31 = {};
    wp::int32 adj_32 = {};
    wp::float32 adj_33 = {};
    wp::float32 adj_34 = {};
    wp::vec_t<2, wp::float32> adj_35 = {};
    wp::float32 adj_36 = {};
    wp::float32 adj_37 = {};
    wp::vec_t<2, wp::float32> adj_38 = {};
    wp::float32 adj_39 = {};
    wp::float32 adj_40 = {};
    wp::float32 adj_41 = {};
    wp::float32 adj_42 = {};
    wp::mat_t<2, 2, wp::float32> adj_43 = {};
    wp::float32 adj_44 = {};
    wp::float32 adj_45 = {};
    wp::float32 adj_46 = {};
    wp::float32 adj_47 = {};
    wp::mat_t<2, 2, wp::float32> adj_48 = {};
    wp::int32 adj_49 = {};
    wp::int32 adj_50 = {};
    wp::int32 adj_51 = {};
    wp::int32 adj_52 = {};
    wp::float32 adj_53 = {};
    wp::int32 adj_54 = {};
    wp::int32 adj_55 = {};
    wp::float32 adj_56 = {};
    wp::float32 adj_57 = {};
    wp::float32 adj_58 = {};
    wp::int32 adj_59 = {};
    wp::int32 adj_60 = {};
    wp::float32 adj_61 = {};
    wp::float32 adj_62 = {};
    wp::int32 adj_63 = {};
    wp::int32 adj_64 = {};
    wp::float32 adj_65 = {};
    wp::float32 adj_66 = {};
    wp::float32 adj_67 = {};
    wp::vec_t<2, wp::float32> adj_68 = {};
    wp::float32 adj_69 = {};
    wp::vec_t<2, wp::float32> adj_70 = {};
    wp::float32 adj_71 = {};
    wp::int32 adj_72 = {};
    wp::int32 adj_73 = {};
    wp::int32 adj_74 = {};
    wp::vec_t<2, wp::float32> adj_75 = {};
    wp::vec_t<2, wp::float32> adj_76 = {};
    wp::vec_t<2, wp::float32> adj_77 = {};
    wp::int32 adj_78 = {};
    wp::int32 adj_79 = {};
    wp::int32 adj_80 = {};
    wp::int32 adj_81 = {};
    wp::float32 adj_82 = {};
    wp::int32 adj_83 = {};
    wp::int32 adj_84 = {};
    wp::int32 adj_85 = {};
    wp::int32 adj_86 = {};
    wp::float32 adj_87 = {};
    wp::vec_t<2, wp::float32> adj_88 = {};
    wp::float32 adj_89 = {};
    wp::vec_t<2, wp::float32> adj_90 = {};
    wp::float32 adj_91 = {};
    wp::vec_t<2, wp::float32> adj_92 = {};
    wp::vec_t<2, wp::float32> adj_93 = {};
    wp::vec_t<2, wp::float32> adj_94 = {};
    wp::vec_t<2, wp::float32> adj_95 = {};
    wp::vec_t<2, wp::float32> adj_96 = {};
    wp::vec_t<2, wp::float32> adj_97 = {};
    wp::vec_t<2, wp::float32> adj_98 = {};
    wp::mat_t<2, 2, wp::float32> adj_99 = {};
    wp::mat_t<2, 2, wp::float32> adj_100 = {};
    wp::vec_t<2, wp::float32> adj_101 = {};
    wp::mat_t<2, 2, wp::float32> adj_102 = {};
    wp::mat_t<2, 2, wp::float32> adj_103 = {};
    wp::mat_t<2, 2, wp::float32> adj_104 = {};
    wp::int32 adj_105 = {};
    wp::int32 adj_106 = {};
    wp::int32 adj_107 = {};
    wp::float32 adj_108 = {};
    wp::int32 adj_109 = {};
    wp::int32 adj_110 = {};
    wp::float32 adj_111 = {};
    wp::float32 adj_112 = {};
    wp::float32 adj_113 = {};
    wp::int32 adj_114 = {};
    wp::int32 adj_115 = {};
    wp::float32 adj_116 = {};
    wp::float32 adj_117 = {};
    wp::int32 adj_118 = {};
    wp::int32 adj_119 = {};
    wp::float32 adj_120 = {};
    wp::float32 adj_121 = {};
    wp::float32 adj_122 = {};
    wp::vec_t<2, wp::float32> adj_123 = {};
    wp::float32 adj_124 = {};
    wp::vec_t<2, wp::float32> adj_125 = {};
    wp::float32 adj_126 = {};
    wp::int32 adj_127 = {};
    wp::int32 adj_128 = {};
    wp::int32 adj_129 = {};
    wp::vec_t<2, wp::float32> adj_130 = {};
    wp::vec_t<2, wp::float32> adj_131 = {};
    wp::vec_t<2, wp::float32> adj_132 = {};
    wp::int32 adj_133 = {};
    wp::int32 adj_134 = {};
    wp::int32 adj_135 = {};
    wp::int32 adj_136 = {};
    wp::float32 adj_137 = {};
    wp::int32 adj_138 = {};
    wp::int32 adj_139 = {};
    wp::int32 adj_140 = {};
    wp::int32 adj_141 = {};
    wp::float32 adj_142 = {};
    wp::vec_t<2, wp::float32> adj_143 = {};
    wp::float32 adj_144 = {};
    wp::vec_t<2, wp::float32> adj_145 = {};
    wp::float32 adj_146 = {};
    wp::vec_t<2, wp::float32> adj_147 = {};
    wp::vec_t<2, wp::float32> adj_148 = {};
    wp::vec_t<2, wp::float32> adj_149 = {};
    wp::vec_t<2, wp::float32> adj_150 = {};
    wp::vec_t<2, wp::float32> adj_151 = {};
    wp::vec_t<2, wp::float32> adj_152 = {};
    wp::vec_t<2, wp::float32> adj_153 = {};
    wp::mat_t<2, 2, wp::float32> adj_154 = {};
    wp::mat_t<2, 2, wp::float32> adj_155 = {};
    wp::vec_t<2, wp::float32> adj_156 = {};
    wp::mat_t<2, 2, wp::float32> adj_157 = {};
    wp::mat_t<2, 2, wp::float32> adj_158 = {};
    wp::mat_t<2, 2, wp::float32> adj_159 = {};
    wp::int32 adj_160 = {};
    wp::int32 adj_161 = {};
    wp::int32 adj_162 = {};
    wp::int32 adj_163 = {};
    wp::float32 adj_164 = {};
    wp::int32 adj_165 = {};
    wp::int32 adj_166 = {};
    wp::float32 adj_167 = {};
    wp::float32 adj_168 = {};
    wp::float32 adj_169 = {};
    wp::int32 adj_170 = {};
    wp::int32 adj_171 = {};
    wp::float32 adj_172 = {};
    wp::float32 adj_173 = {};
    wp::int32 adj_174 = {};
    wp::int32 adj_175 = {};
    wp::float32 adj_176 = {};
    wp::float32 adj_177 = {};
    wp::float32 adj_178 = {};
    wp::vec_t<2, wp::float32> adj_179 = {};
    wp::float32 adj_180 = {};
    wp::vec_t<2, wp::float32> adj_181 = {};
    wp::float32 adj_182 = {};
    wp::int32 adj_183 = {};
    wp::int32 adj_184 = {};
    wp::int32 adj_185 = {};
    wp::vec_t<2, wp::float32> adj_186 = {};
    wp::vec_t<2, wp::float32> adj_187 = {};
    wp::vec_t<2, wp::float32> adj_188 = {};
    wp::int32 adj_189 = {};
    wp::int32 adj_190 = {};
    wp::int32 adj_191 = {};
    wp::int32 adj_192 = {};
    wp::float32 adj_193 = {};
    wp::int32 adj_194 = {};
    wp::int32 adj_195 = {};
    wp::int32 adj_196 = {};
    wp::int32 adj_197 = {};
    wp::float32 adj_198 = {};
    wp::vec_t<2, wp::float32> adj_199 = {};
    wp::float32 adj_200 = {};
    wp::vec_t<2, wp::float32> adj_201 = {};
    wp::float32 adj_202 = {};
    wp::vec_t<2, wp::float32> adj_203 = {};
    wp::vec_t<2, wp::float32> adj_204 = {};
    wp::vec_t<2, wp::float32> adj_205 = {};
    wp::vec_t<2, wp::float32> adj_206 = {};
    wp::vec_t<2, wp::float32> adj_207 = {};
    wp::vec_t<2, wp::float32> adj_208 = {};
    wp::vec_t<2, wp::float32> adj_209 = {};
    wp::mat_t<2, 2, wp::float32> adj_210 = {};
    wp::mat_t<2, 2, wp::float32> adj_211 = {};
    wp::vec_t<2, wp::float32> adj_212 = {};
    wp::mat_t<2, 2, wp::float32> adj_213 = {};
    wp::mat_t<2, 2, wp::float32> adj_214 = {};
    wp::mat_t<2, 2, wp::float32> adj_215 = {};
    wp::int32 adj_216 = {};
    wp::int32 adj_217 = {};
    wp::int32 adj_218 = {};
    wp::float32 adj_219 = {};
    wp::int32 adj_220 = {};
    wp::int32 adj_221 = {};
    wp::float32 adj_222 = {};
    wp::float32 adj_223 = {};
    wp::float32 adj_224 = {};
    wp::int32 adj_225 = {};
    wp::int32 adj_226 = {};
    wp::float32 adj_227 = {};
    wp::float32 adj_228 = {};
    wp::int32 adj_229 = {};
    wp::int32 adj_230 = {};
    wp::float32 adj_231 = {};
    wp::float32 adj_232 = {};
    wp::float32 adj_233 = {};
    wp::vec_t<2, wp::float32> adj_234 = {};
    wp::float32 adj_235 = {};
    wp::vec_t<2, wp::float32> adj_236 = {};
    wp::float32 adj_237 = {};
    wp::int32 adj_238 = {};
    wp::int32 adj_239 = {};
    wp::int32 adj_240 = {};
    wp::vec_t<2, wp::float32> adj_241 = {};
    wp::vec_t<2, wp::float32> adj_242 = {};
    wp::vec_t<2, wp::float32> adj_243 = {};
    wp::int32 adj_244 = {};
    wp::int32 adj_245 = {};
    wp::int32 adj_246 = {};
    wp::int32 adj_247 = {};
    wp::float32 adj_248 = {};
    wp::int32 adj_249 = {};
    wp::int32 adj_250 = {};
    wp::int32 adj_251 = {};
    wp::int32 adj_252 = {};
    wp::float32 adj_253 = {};
    wp::vec_t<2, wp::float32> adj_254 = {};
    wp::float32 adj_255 = {};
    wp::vec_t<2, wp::float32> adj_256 = {};
    wp::float32 adj_257 = {};
    wp::vec_t<2, wp::float32> adj_258 = {};
    wp::vec_t<2, wp::float32> adj_259 = {};
    wp::vec_t<2, wp::float32> adj_260 = {};
    wp::vec_t<2, wp::float32> adj_261 = {};
    wp::vec_t<2, wp::float32> adj_262 = {};
    wp::vec_t<2, wp::float32> adj_263 = {};
    wp::vec_t<2, wp::float32> adj_264 = {};
    wp::mat_t<2, 2, wp::float32> adj_265 = {};
    wp::mat_t<2, 2, wp::float32> adj_266 = {};
    wp::vec_t<2, wp::float32> adj_267 = {};
    wp::mat_t<2, 2, wp::float32> adj_268 = {};
    wp::mat_t<2, 2, wp::float32> adj_269 = {};
    wp::mat_t<2, 2, wp::float32> adj_270 = {};
    wp::int32 adj_271 = {};
    bool adj_272 = {};
    wp::float32 adj_273 = {};
    wp::float32 adj_274 = {};
    wp::float32 adj_275 = {};
    wp::float32 adj_276 = {};
    wp::float32 adj_277 = {};
    wp::float32 adj_278 = {};
    wp::float32 adj_279 = {};
    wp::int32 adj_280 = {};
    bool adj_281 = {};
    wp::float32 adj_282 = {};
    wp::float32 adj_283 = {};
    wp::float32 adj_284 = {};
    wp::float32 adj_285 = {};
    wp::float32 adj_286 = {};
    wp::float32 adj_287 = {};
    wp::float32 adj_288 = {};
    wp::float32 adj_289 = {};
    wp::mat_t<2, 2, wp::float32> adj_290 = {};
    wp::vec_t<2, wp::float32> adj_291 = {};
    wp::vec_t<2, wp::float32> adj_292 = {};
    wp::vec_t<2, wp::float32> adj_293 = {};
    wp::vec_t<2, wp::float32> adj_294 = {};
    wp::float32 adj_295 = {};
    wp::float32 adj_296 = {};
    wp::vec_t<2, wp::float32> adj_297 = {};
    wp::vec_t<2, wp::float32> adj_298 = {};
    wp::vec_t<2, wp::float32> adj_299 = {};
    wp::vec_t<2, wp::float32> adj_300 = {};
    wp::float32 adj_301 = {};
    wp::float32 adj_302 = {};
    wp::float32 adj_303 = {};
    wp::float32 adj_304 = {};
    wp::vec_t<2, wp::float32> adj_305 = {};
    wp::vec_t<2, wp::float32> adj_306 = {};
    wp::vec_t<2, wp::float32> adj_307 = {};
    bool adj_308 = {};
    wp::int32 adj_309 = {};
    wp::float32 adj_310 = {};
    wp::float32 adj_311 = {};
    bool adj_312 = {};
    wp::int32 adj_313 = {};
    wp::float32 adj_314 = {};
    wp::float32 adj_315 = {};
    bool adj_316 = {};
    wp::float32 adj_317 = {};
    wp::int32 adj_318 = {};
    wp::float32 adj_319 = {};
    wp::vec_t<2, wp::float32> adj_320 = {};
    wp::int32 adj_321 = {};
    wp::float32 adj_322 = {};
    wp::float32 adj_323 = {};
    wp::float32 adj_324 = {};
    wp::int32 adj_325 = {};
    wp::float32 adj_326 = {};
    wp::vec_t<2, wp::float32> adj_327 = {};
    wp::vec_t<2, wp::float32> adj_328 = {};
    wp::vec_t<2, wp::float32> adj_329 = {};
    bool adj_330 = {};
    wp::int32 adj_331 = {};
    wp::float32 adj_332 = {};
    wp::float32 adj_333 = {};
    bool adj_334 = {};
    wp::float32 adj_335 = {};
    wp::int32 adj_336 = {};
    wp::float32 adj_337 = {};
    wp::float32 adj_338 = {};
    wp::float32 adj_339 = {};
    wp::float32 adj_340 = {};
    bool adj_341 = {};
    wp::float32 adj_342 = {};
    wp::int32 adj_343 = {};
    wp::float32 adj_344 = {};
    wp::vec_t<2, wp::float32> adj_345 = {};
    wp::float32 adj_346 = {};
    wp::int32 adj_347 = {};
    wp::float32 adj_348 = {};
    wp::float32 adj_349 = {};
    wp::float32 adj_350 = {};
    wp::int32 adj_351 = {};
    wp::float32 adj_352 = {};
    wp::vec_t<2, wp::float32> adj_353 = {};
    wp::vec_t<2, wp::float32> adj_354 = {};
    wp::vec_t<2, wp::float32> adj_355 = {};
    bool adj_356 = {};
    wp::int32 adj_357 = {};
    wp::float32 adj_358 = {};
    wp::float32 adj_359 = {};
    bool adj_360 = {};
    wp::int32 adj_361 = {};
    wp::float32 adj_362 = {};
    wp::float32 adj_363 = {};
    bool adj_364 = {};
    wp::int32 adj_365 = {};
    wp::float32 adj_366 = {};
    wp::float32 adj_367 = {};
    wp::vec_t<2, wp::float32> adj_368 = {};
    wp::int32 adj_369 = {};
    wp::float32 adj_370 = {};
    wp::int32 adj_371 = {};
    wp::float32 adj_372 = {};
    wp::float32 adj_373 = {};
    wp::float32 adj_374 = {};
    wp::vec_t<2, wp::float32> adj_375 = {};
    wp::vec_t<2, wp::float32> adj_376 = {};
    wp::vec_t<2, wp::float32> adj_377 = {};
    bool adj_378 = {};
    wp::int32 adj_379 = {};
    wp::float32 adj_380 = {};
    wp::float32 adj_381 = {};
    bool adj_382 = {};
    wp::float32 adj_383 = {};
    wp::int32 adj_384 = {};
    wp::float32 adj_385 = {};
    wp::float32 adj_386 = {};
    wp::float32 adj_387 = {};
    wp::float32 adj_388 = {};
    bool adj_389 = {};
    wp::int32 adj_390 = {};
    wp::float32 adj_391 = {};
    wp::float32 adj_392 = {};
    wp::vec_t<2, wp::float32> adj_393 = {};
    wp::float32 adj_394 = {};
    wp::int32 adj_395 = {};
    wp::float32 adj_396 = {};
    wp::int32 adj_397 = {};
    wp::float32 adj_398 = {};
    wp::float32 adj_399 = {};
    wp::float32 adj_400 = {};
    wp::vec_t<2, wp::float32> adj_401 = {};
    wp::vec_t<2, wp::float32> adj_402 = {};
    wp::vec_t<2, wp::float32> adj_403 = {};
    wp::vec_t<4, wp::float32> adj_404 = {};
    wp::vec_t<4, wp::float32> adj_405 = {};
    wp::vec_t<4, wp::float32> adj_406 = {};
    wp::int32 adj_407 = {};
    bool adj_408 = {};
    SceneParams_cc0d9e86 adj_409 = {};
    wp::vec_t<4, wp::float32> adj_410 = {};
    SceneParams_cc0d9e86 adj_411 = {};
    wp::vec_t<4, wp::float32> adj_412 = {};
    bool adj_413 = {};
    wp::int32 adj_414 = {};
    wp::float32 adj_415 = {};
    bool adj_416 = {};
    wp::int32 adj_417 = {};
    wp::float32 adj_418 = {};
    bool adj_419 = {};
    wp::int32 adj_420 = {};
    wp::float32 adj_421 = {};
    bool adj_422 = {};
    wp::int32 adj_423 = {};
    wp::float32 adj_424 = {};
    bool adj_425 = {};
    bool adj_426 = {};
    wp::int32 adj_427 = {};
    wp::float32 adj_428 = {};
    wp::float32 adj_429 = {};
    bool adj_430 = {};
    wp::int32 adj_431 = {};
    wp::float32 adj_432 = {};
    wp::float32 adj_433 = {};
    bool adj_434 = {};
    wp::float32 adj_435 = {};
    wp::int32 adj_436 = {};
    wp::float32 adj_437 = {};
    wp::float32 adj_438 = {};
    bool adj_439 = {};
    wp::int32 adj_440 = {};
    wp::float32 adj_441 = {};
    wp::float32 adj_442 = {};
    bool adj_443 = {};
    wp::float32 adj_444 = {};
    bool adj_445 = {};
    bool adj_446 = {};
    wp::int32 adj_447 = {};
    wp::int32 adj_448 = {};
    //---------
    // forward
    // def g2p(                                                                               <L 316>
    // p = wp.tid()                                                                           <L 334>
    var_0 = builtin_tid1d();
    // if not within_grid(x[p], grid):                                                        <L 335>
    var_1 = wp::address(var_x, var_0);
    var_3 = wp::load(var_1);
    var_2 = within_grid_0(var_3, var_grid);
    var_4 = wp::unot(var_2);
    if (var_4) {
        // wp.atomic_min(bad_particle, 0, p)                                                  <L 336>
        // var_6 = wp::atomic_min(var_bad_particle, var_5, var_0);
        // return                                                                             <L 337>
        goto label0;
    }
    // s = scene_of[p]                                                                        <L 338>
    var_7 = wp::address(var_scene_of, var_0);
    var_9 = wp::load(var_7);
    var_8 = wp::copy(var_9);
    // xp = x[p]                                                                              <L 339>
    var_10 = wp::address(var_x, var_0);
    var_12 = wp::load(var_10);
    var_11 = wp::copy(var_12);
    // fx = grid_coord(xp, grid)                                                              <L 340>
    var_13 = grid_coord_0(var_11, var_grid);
    // wx = shape_weights(fx[0], SHAPE)                                                       <L 341>
    var_15 = wp::extract(var_13, var_14);
    var_17 = shape_weights_0(var_15, var_16);
    // wy = shape_weights(fx[1], SHAPE)                                                       <L 342>
    var_19 = wp::extract(var_13, var_18);
    var_20 = shape_weights_0(var_19, var_16);
    // gx = shape_grads(fx[0], SHAPE)                                                         <L 343>
    var_22 = wp::extract(var_13, var_21);
    var_23 = shape_grads_0(var_22, var_16);
    // gy = shape_grads(fx[1], SHAPE)                                                         <L 344>
    var_25 = wp::extract(var_13, var_24);
    var_26 = shape_grads_0(var_25, var_16);
    // bx = int(wx[0])                                                                        <L 345>
    var_28 = wp::extract(var_17, var_27);
    var_29 = wp::int(var_28);
    // by = int(wy[0])                                                                        <L 346>
    var_31 = wp::extract(var_20, var_30);
    var_32 = wp::int(var_31);
    // v_pic = wp.vec2(0.0, 0.0)                                                              <L 347>
    var_35 = wp::vec_t<2, wp::float32>(var_33, var_34);
    // dv = wp.vec2(0.0, 0.0)                                                                 <L 348>
    var_38 = wp::vec_t<2, wp::float32>(var_36, var_37);
    // vel_grad = wp.mat22(0.0, 0.0, 0.0, 0.0)                                                <L 349>
    var_43 = wp::mat_t<2, 2, wp::float32>(var_39, var_40, var_41, var_42);
    // b_mat = wp.mat22(0.0, 0.0, 0.0, 0.0)                                                   <L 350>
    var_48 = wp::mat_t<2, 2, wp::float32>(var_44, var_45, var_46, var_47);
    // for a in range(SUPPORT):                                                               <L 351>
    // for b in range(SUPPORT):                                                               <L 352>
    // w = wx[a + 1] * wy[b + 1]                                                              <L 353>
    var_52 = wp::add(var_49, var_51);
    var_53 = wp::extract(var_17, var_52);
    var_55 = wp::add(var_50, var_54);
    var_56 = wp::extract(var_20, var_55);
    var_57 = wp::mul(var_53, var_56);
    // grad = wp.vec2(gx[a] * wy[b + 1], wx[a + 1] * gy[b]) * grid.inv_dx                     <L 354>
    var_58 = wp::extract(var_23, var_49);
    var_60 = wp::add(var_50, var_59);
    var_61 = wp::extract(var_20, var_60);
    var_62 = wp::mul(var_58, var_61);
    var_64 = wp::add(var_49, var_63);
    var_65 = wp::extract(var_17, var_64);
    var_66 = wp::extract(var_26, var_50);
    var_67 = wp::mul(var_65, var_66);
    var_68 = wp::vec_t<2, wp::float32>(var_62, var_67);
    var_69 = &((var_grid).inv_dx);
    var_71 = wp::load(var_69);
    var_70 = wp::mul(var_68, var_71);
    // idx = node_index(s, bx + a, by + b, grid)                                              <L 355>
    var_72 = wp::add(var_29, var_49);
    var_73 = wp::add(var_32, var_50);
    var_74 = node_index_0(var_8, var_72, var_73, var_grid);
    // vi = grid_v[idx]                                                                       <L 356>
    var_75 = wp::address(var_grid_v, var_74);
    var_77 = wp::load(var_75);
    var_76 = wp::copy(var_77);
    // xi = wp.vec2(float(bx + a - grid.pad), float(by + b - grid.pad)) * grid.dx             <L 357>
    var_78 = wp::add(var_29, var_49);
    var_79 = &((var_grid).pad);
    var_81 = wp::load(var_79);
    var_80 = wp::sub(var_78, var_81);
    var_82 = wp::float(var_80);
    var_83 = wp::add(var_32, var_50);
    var_84 = &((var_grid).pad);
    var_86 = wp::load(var_84);
    var_85 = wp::sub(var_83, var_86);
    var_87 = wp::float(var_85);
    var_88 = wp::vec_t<2, wp::float32>(var_82, var_87);
    var_89 = &((var_grid).dx);
    var_91 = wp::load(var_89);
    var_90 = wp::mul(var_88, var_91);
    // v_pic = v_pic + w * vi                                                                 <L 358>
    var_92 = wp::mul(var_57, var_76);
    var_93 = wp::add(var_35, var_92);
    // dv = dv + w * (vi - grid_v_old[idx])                                                   <L 359>
    var_94 = wp::address(var_grid_v_old, var_74);
    var_96 = wp::load(var_94);
    var_95 = wp::sub(var_76, var_96);
    var_97 = wp::mul(var_57, var_95);
    var_98 = wp::add(var_38, var_97);
    // vel_grad = vel_grad + wp.outer(vi, grad)                                               <L 360>
    var_99 = wp::outer(var_76, var_70);
    var_100 = wp::add(var_43, var_99);
    // b_mat = b_mat + w * wp.outer(vi, xi - xp)                                              <L 361>
    var_101 = wp::sub(var_90, var_11);
    var_102 = wp::outer(var_76, var_101);
    var_103 = wp::mul(var_57, var_102);
    var_104 = wp::add(var_48, var_103);
    // w = wx[a + 1] * wy[b + 1]                                                              <L 353>
    var_107 = wp::add(var_49, var_106);
    var_108 = wp::extract(var_17, var_107);
    var_110 = wp::add(var_105, var_109);
    var_111 = wp::extract(var_20, var_110);
    var_112 = wp::mul(var_108, var_111);
    // grad = wp.vec2(gx[a] * wy[b + 1], wx[a + 1] * gy[b]) * grid.inv_dx                     <L 354>
    var_113 = wp::extract(var_23, var_49);
    var_115 = wp::add(var_105, var_114);
    var_116 = wp::extract(var_20, var_115);
    var_117 = wp::mul(var_113, var_116);
    var_119 = wp::add(var_49, var_118);
    var_120 = wp::extract(var_17, var_119);
    var_121 = wp::extract(var_26, var_105);
    var_122 = wp::mul(var_120, var_121);
    var_123 = wp::vec_t<2, wp::float32>(var_117, var_122);
    var_124 = &((var_grid).inv_dx);
    var_126 = wp::load(var_124);
    var_125 = wp::mul(var_123, var_126);
    // idx = node_index(s, bx + a, by + b, grid)                                              <L 355>
    var_127 = wp::add(var_29, var_49);
    var_128 = wp::add(var_32, var_105);
    var_129 = node_index_0(var_8, var_127, var_128, var_grid);
    // vi = grid_v[idx]                                                                       <L 356>
    var_130 = wp::address(var_grid_v, var_129);
    var_132 = wp::load(var_130);
    var_131 = wp::copy(var_132);
    // xi = wp.vec2(float(bx + a - grid.pad), float(by + b - grid.pad)) * grid.dx             <L 357>
    var_133 = wp::add(var_29, var_49);
    var_134 = &((var_grid).pad);
    var_136 = wp::load(var_134);
    var_135 = wp::sub(var_133, var_136);
    var_137 = wp::float(var_135);
    var_138 = wp::add(var_32, var_105);
    var_139 = &((var_grid).pad);
    var_141 = wp::load(var_139);
    var_140 = wp::sub(var_138, var_141);
    var_142 = wp::float(var_140);
    var_143 = wp::vec_t<2, wp::float32>(var_137, var_142);
    var_144 = &((var_grid).dx);
    var_146 = wp::load(var_144);
    var_145 = wp::mul(var_143, var_146);
    // v_pic = v_pic + w * vi                                                                 <L 358>
    var_147 = wp::mul(var_112, var_131);
    var_148 = wp::add(var_93, var_147);
    // dv = dv + w * (vi - grid_v_old[idx])                                                   <L 359>
    var_149 = wp::address(var_grid_v_old, var_129);
    var_151 = wp::load(var_149);
    var_150 = wp::sub(var_131, var_151);
    var_152 = wp::mul(var_112, var_150);
    var_153 = wp::add(var_98, var_152);
    // vel_grad = vel_grad + wp.outer(vi, grad)                                               <L 360>
    var_154 = wp::outer(var_131, var_125);
    var_155 = wp::add(var_100, var_154);
    // b_mat = b_mat + w * wp.outer(vi, xi - xp)                                              <L 361>
    var_156 = wp::sub(var_145, var_11);
    var_157 = wp::outer(var_131, var_156);
    var_158 = wp::mul(var_112, var_157);
    var_159 = wp::add(var_104, var_158);
    // for b in range(SUPPORT):                                                               <L 352>
    // w = wx[a + 1] * wy[b + 1]                                                              <L 353>
    var_163 = wp::add(var_160, var_162);
    var_164 = wp::extract(var_17, var_163);
    var_166 = wp::add(var_161, var_165);
    var_167 = wp::extract(var_20, var_166);
    var_168 = wp::mul(var_164, var_167);
    // grad = wp.vec2(gx[a] * wy[b + 1], wx[a + 1] * gy[b]) * grid.inv_dx                     <L 354>
    var_169 = wp::extract(var_23, var_160);
    var_171 = wp::add(var_161, var_170);
    var_172 = wp::extract(var_20, var_171);
    var_173 = wp::mul(var_169, var_172);
    var_175 = wp::add(var_160, var_174);
    var_176 = wp::extract(var_17, var_175);
    var_177 = wp::extract(var_26, var_161);
    var_178 = wp::mul(var_176, var_177);
    var_179 = wp::vec_t<2, wp::float32>(var_173, var_178);
    var_180 = &((var_grid).inv_dx);
    var_182 = wp::load(var_180);
    var_181 = wp::mul(var_179, var_182);
    // idx = node_index(s, bx + a, by + b, grid)                                              <L 355>
    var_183 = wp::add(var_29, var_160);
    var_184 = wp::add(var_32, var_161);
    var_185 = node_index_0(var_8, var_183, var_184, var_grid);
    // vi = grid_v[idx]                                                                       <L 356>
    var_186 = wp::address(var_grid_v, var_185);
    var_188 = wp::load(var_186);
    var_187 = wp::copy(var_188);
    // xi = wp.vec2(float(bx + a - grid.pad), float(by + b - grid.pad)) * grid.dx             <L 357>
    var_189 = wp::add(var_29, var_160);
    var_190 = &((var_grid).pad);
    var_192 = wp::load(var_190);
    var_191 = wp::sub(var_189, var_192);
    var_193 = wp::float(var_191);
    var_194 = wp::add(var_32, var_161);
    var_195 = &((var_grid).pad);
    var_197 = wp::load(var_195);
    var_196 = wp::sub(var_194, var_197);
    var_198 = wp::float(var_196);
    var_199 = wp::vec_t<2, wp::float32>(var_193, var_198);
    var_200 = &((var_grid).dx);
    var_202 = wp::load(var_200);
    var_201 = wp::mul(var_199, var_202);
    // v_pic = v_pic + w * vi                                                                 <L 358>
    var_203 = wp::mul(var_168, var_187);
    var_204 = wp::add(var_148, var_203);
    // dv = dv + w * (vi - grid_v_old[idx])                                                   <L 359>
    var_205 = wp::address(var_grid_v_old, var_185);
    var_207 = wp::load(var_205);
    var_206 = wp::sub(var_187, var_207);
    var_208 = wp::mul(var_168, var_206);
    var_209 = wp::add(var_153, var_208);
    // vel_grad = vel_grad + wp.outer(vi, grad)                                               <L 360>
    var_210 = wp::outer(var_187, var_181);
    var_211 = wp::add(var_155, var_210);
    // b_mat = b_mat + w * wp.outer(vi, xi - xp)                                              <L 361>
    var_212 = wp::sub(var_201, var_11);
    var_213 = wp::outer(var_187, var_212);
    var_214 = wp::mul(var_168, var_213);
    var_215 = wp::add(var_159, var_214);
    // w = wx[a + 1] * wy[b + 1]                                                              <L 353>
    var_218 = wp::add(var_160, var_217);
    var_219 = wp::extract(var_17, var_218);
    var_221 = wp::add(var_216, var_220);
    var_222 = wp::extract(var_20, var_221);
    var_223 = wp::mul(var_219, var_222);
    // grad = wp.vec2(gx[a] * wy[b + 1], wx[a + 1] * gy[b]) * grid.inv_dx                     <L 354>
    var_224 = wp::extract(var_23, var_160);
    var_226 = wp::add(var_216, var_225);
    var_227 = wp::extract(var_20, var_226);
    var_228 = wp::mul(var_224, var_227);
    var_230 = wp::add(var_160, var_229);
    var_231 = wp::extract(var_17, var_230);
    var_232 = wp::extract(var_26, var_216);
    var_233 = wp::mul(var_231, var_232);
    var_234 = wp::vec_t<2, wp::float32>(var_228, var_233);
    var_235 = &((var_grid).inv_dx);
    var_237 = wp::load(var_235);
    var_236 = wp::mul(var_234, var_237);
    // idx = node_index(s, bx + a, by + b, grid)                                              <L 355>
    var_238 = wp::add(var_29, var_160);
    var_239 = wp::add(var_32, var_216);
    var_240 = node_index_0(var_8, var_238, var_239, var_grid);
    // vi = grid_v[idx]                                                                       <L 356>
    var_241 = wp::address(var_grid_v, var_240);
    var_243 = wp::load(var_241);
    var_242 = wp::copy(var_243);
    // xi = wp.vec2(float(bx + a - grid.pad), float(by + b - grid.pad)) * grid.dx             <L 357>
    var_244 = wp::add(var_29, var_160);
    var_245 = &((var_grid).pad);
    var_247 = wp::load(var_245);
    var_246 = wp::sub(var_244, var_247);
    var_248 = wp::float(var_246);
    var_249 = wp::add(var_32, var_216);
    var_250 = &((var_grid).pad);
    var_252 = wp::load(var_250);
    var_251 = wp::sub(var_249, var_252);
    var_253 = wp::float(var_251);
    var_254 = wp::vec_t<2, wp::float32>(var_248, var_253);
    var_255 = &((var_grid).dx);
    var_257 = wp::load(var_255);
    var_256 = wp::mul(var_254, var_257);
    // v_pic = v_pic + w * vi                                                                 <L 358>
    var_258 = wp::mul(var_223, var_242);
    var_259 = wp::add(var_204, var_258);
    // dv = dv + w * (vi - grid_v_old[idx])                                                   <L 359>
    var_260 = wp::address(var_grid_v_old, var_240);
    var_262 = wp::load(var_260);
    var_261 = wp::sub(var_242, var_262);
    var_263 = wp::mul(var_223, var_261);
    var_264 = wp::add(var_209, var_263);
    // vel_grad = vel_grad + wp.outer(vi, grad)                                               <L 360>
    var_265 = wp::outer(var_242, var_236);
    var_266 = wp::add(var_211, var_265);
    // b_mat = b_mat + w * wp.outer(vi, xi - xp)                                              <L 361>
    var_267 = wp::sub(var_256, var_11);
    var_268 = wp::outer(var_242, var_267);
    var_269 = wp::mul(var_223, var_268);
    var_270 = wp::add(var_215, var_269);
    // if apic == 1:                                                                          <L 362>
    var_272 = (var_apic == var_271);
    if (var_272) {
        // d_inv = 4.0 * grid.inv_dx * grid.inv_dx                                            <L 364>
        var_274 = &((var_grid).inv_dx);
        var_276 = wp::load(var_274);
        var_275 = wp::mul(var_273, var_276);
        var_277 = &((var_grid).inv_dx);
        var_279 = wp::load(var_277);
        var_278 = wp::mul(var_275, var_279);
        // if SHAPE == LINEAR:                                                                <L 365>
        var_281 = (var_16 == var_280);
        if (var_281) {
            // d_inv = 3.0 * grid.inv_dx * grid.inv_dx                                        <L 366>
            var_283 = &((var_grid).inv_dx);
            var_285 = wp::load(var_283);
            var_284 = wp::mul(var_282, var_285);
            var_286 = &((var_grid).inv_dx);
            var_288 = wp::load(var_286);
            var_287 = wp::mul(var_284, var_288);
        }
        var_289 = wp::where(var_281, var_287, var_278);
        // affine[p] = b_mat * d_inv                                                          <L 367>
        var_290 = wp::mul(var_270, var_289);
        // wp::array_store(var_affine, var_0, var_290);
        // v[p] = v_pic                                                                       <L 368>
        // wp::array_store(var_v, var_0, var_259);
    }
    if (!var_272) {
        // v[p] = flip_ratio * (v[p] + dv) + (1.0 - flip_ratio) * v_pic                       <L 370>
        var_291 = wp::address(var_v, var_0);
        var_293 = wp::load(var_291);
        var_292 = wp::add(var_293, var_264);
        var_294 = wp::mul(var_flip_ratio, var_292);
        var_296 = wp::sub(var_295, var_flip_ratio);
        var_297 = wp::mul(var_296, var_259);
        var_298 = wp::add(var_294, var_297);
        // wp::array_store(var_v, var_0, var_298);
    }
    // x_new = xp + dt * v_pic                                                                <L 371>
    var_299 = wp::mul(var_dt, var_259);
    var_300 = wp::add(var_11, var_299);
    // slack = 0.5 * grid.dx                                                                  <L 374>
    var_302 = &((var_grid).dx);
    var_304 = wp::load(var_302);
    var_303 = wp::mul(var_301, var_304);
    // vp = v[p]                                                                              <L 375>
    var_305 = wp::address(var_v, var_0);
    var_307 = wp::load(var_305);
    var_306 = wp::copy(var_307);
    // if x_new[0] < 0.0 and x_new[0] > -slack:                                               <L 376>
    var_310 = wp::extract(var_300, var_309);
    var_312 = (var_310 < var_311);
    var_308 = var_312;
    if (var_308) {
        var_314 = wp::extract(var_300, var_313);
        var_315 = wp::neg(var_303);
        var_316 = (var_314 > var_315);
        var_308 = var_308 && var_316;
    }
    if (var_308) {
        // x_new = wp.vec2(0.0, x_new[1])                                                     <L 377>
        var_319 = wp::extract(var_300, var_318);
        var_320 = wp::vec_t<2, wp::float32>(var_317, var_319);
        // vp = wp.vec2(wp.max(vp[0], 0.0), vp[1])                                            <L 378>
        var_322 = wp::extract(var_306, var_321);
        var_324 = wp::max(var_322, var_323);
        var_326 = wp::extract(var_306, var_325);
        var_327 = wp::vec_t<2, wp::float32>(var_324, var_326);
    }
    var_328 = wp::where(var_308, var_320, var_300);
    var_329 = wp::where(var_308, var_327, var_306);
    // if x_new[0] > grid.length_x and x_new[0] < grid.length_x + slack:                      <L 379>
    var_332 = wp::extract(var_328, var_331);
    var_333 = &((var_grid).length_x);
    var_335 = wp::load(var_333);
    var_334 = (var_332 > var_335);
    var_330 = var_334;
    if (var_330) {
        var_337 = wp::extract(var_328, var_336);
        var_338 = &((var_grid).length_x);
        var_340 = wp::load(var_338);
        var_339 = wp::add(var_340, var_303);
        var_341 = (var_337 < var_339);
        var_330 = var_330 && var_341;
    }
    if (var_330) {
        // x_new = wp.vec2(grid.length_x, x_new[1])                                           <L 380>
        var_342 = &((var_grid).length_x);
        var_344 = wp::extract(var_328, var_343);
        var_346 = wp::load(var_342);
        var_345 = wp::vec_t<2, wp::float32>(var_346, var_344);
        // vp = wp.vec2(wp.min(vp[0], 0.0), vp[1])                                            <L 381>
        var_348 = wp::extract(var_329, var_347);
        var_350 = wp::min(var_348, var_349);
        var_352 = wp::extract(var_329, var_351);
        var_353 = wp::vec_t<2, wp::float32>(var_350, var_352);
    }
    var_354 = wp::where(var_330, var_345, var_328);
    var_355 = wp::where(var_330, var_353, var_329);
    // if x_new[1] < 0.0 and x_new[1] > -slack:                                               <L 382>
    var_358 = wp::extract(var_354, var_357);
    var_360 = (var_358 < var_359);
    var_356 = var_360;
    if (var_356) {
        var_362 = wp::extract(var_354, var_361);
        var_363 = wp::neg(var_303);
        var_364 = (var_362 > var_363);
        var_356 = var_356 && var_364;
    }
    if (var_356) {
        // x_new = wp.vec2(x_new[0], 0.0)                                                     <L 383>
        var_366 = wp::extract(var_354, var_365);
        var_368 = wp::vec_t<2, wp::float32>(var_366, var_367);
        // vp = wp.vec2(vp[0], wp.max(vp[1], 0.0))                                            <L 384>
        var_370 = wp::extract(var_355, var_369);
        var_372 = wp::extract(var_355, var_371);
        var_374 = wp::max(var_372, var_373);
        var_375 = wp::vec_t<2, wp::float32>(var_370, var_374);
    }
    var_376 = wp::where(var_356, var_368, var_354);
    var_377 = wp::where(var_356, var_375, var_355);
    // if x_new[1] > grid.length_y and x_new[1] < grid.length_y + slack:                      <L 385>
    var_380 = wp::extract(var_376, var_379);
    var_381 = &((var_grid).length_y);
    var_383 = wp::load(var_381);
    var_382 = (var_380 > var_383);
    var_378 = var_382;
    if (var_378) {
        var_385 = wp::extract(var_376, var_384);
        var_386 = &((var_grid).length_y);
        var_388 = wp::load(var_386);
        var_387 = wp::add(var_388, var_303);
        var_389 = (var_385 < var_387);
        var_378 = var_378 && var_389;
    }
    if (var_378) {
        // x_new = wp.vec2(x_new[0], grid.length_y)                                           <L 386>
        var_391 = wp::extract(var_376, var_390);
        var_392 = &((var_grid).length_y);
        var_394 = wp::load(var_392);
        var_393 = wp::vec_t<2, wp::float32>(var_391, var_394);
        // vp = wp.vec2(vp[0], wp.min(vp[1], 0.0))                                            <L 387>
        var_396 = wp::extract(var_377, var_395);
        var_398 = wp::extract(var_377, var_397);
        var_400 = wp::min(var_398, var_399);
        var_401 = wp::vec_t<2, wp::float32>(var_396, var_400);
    }
    var_402 = wp::where(var_378, var_393, var_376);
    var_403 = wp::where(var_378, var_401, var_377);
    // v[p] = vp                                                                              <L 388>
    // wp::array_store(var_v, var_0, var_403);
    // x[p] = x_new                                                                           <L 389>
    // wp::array_store(var_x, var_0, var_402);
    // new_sig = stress[p]                                                                    <L 390>
    var_404 = wp::address(var_stress, var_0);
    var_406 = wp::load(var_404);
    var_405 = wp::copy(var_406);
    // if with_stress == 1:                                                                   <L 391>
    var_408 = (var_with_stress == var_407);
    if (var_408) {
        // new_sig = constitutive_update(p, vel_grad, dt, scenes[s], stress, volume)          <L 392>
        var_409 = wp::address(var_scenes, var_8);
        var_411 = wp::load(var_409);
        var_410 = particle_kernels__locals__constitutive_update_0(var_0, var_266, var_dt, var_411, var_stress, var_volume);
    }
    var_412 = wp::where(var_408, var_410, var_405);
    // finite = wp.isfinite(x_new[0]) and wp.isfinite(x_new[1]) and wp.isfinite(new_sig[0]) and wp.isfinite(new_sig[1])       <L 394>
    var_415 = wp::extract(var_402, var_414);
    var_416 = wp::isfinite(var_415);
    var_413 = var_416;
    if (var_413) {
        var_418 = wp::extract(var_402, var_417);
        var_419 = wp::isfinite(var_418);
        var_413 = var_413 && var_419;
    }
    if (var_413) {
        var_421 = wp::extract(var_412, var_420);
        var_422 = wp::isfinite(var_421);
        var_413 = var_413 && var_422;
    }
    if (var_413) {
        var_424 = wp::extract(var_412, var_423);
        var_425 = wp::isfinite(var_424);
        var_413 = var_413 && var_425;
    }
    // inside = x_new[0] >= 0.0 and x_new[0] <= grid.length_x and x_new[1] >= 0.0 and x_new[1] <= grid.length_y       <L 395>
    var_428 = wp::extract(var_402, var_427);
    var_430 = (var_428 >= var_429);
    var_426 = var_430;
    if (var_426) {
        var_432 = wp::extract(var_402, var_431);
        var_433 = &((var_grid).length_x);
        var_435 = wp::load(var_433);
        var_434 = (var_432 <= var_435);
        var_426 = var_426 && var_434;
    }
    if (var_426) {
        var_437 = wp::extract(var_402, var_436);
        var_439 = (var_437 >= var_438);
        var_426 = var_426 && var_439;
    }
    if (var_426) {
        var_441 = wp::extract(var_402, var_440);
        var_442 = &((var_grid).length_y);
        var_444 = wp::load(var_442);
        var_443 = (var_441 <= var_444);
        var_426 = var_426 && var_443;
    }
    // if not (finite and inside):                                                            <L 396>
    var_445 = var_413;
    if (var_445) {
        var_445 = var_445 && var_426;
    }
    var_446 = wp::unot(var_445);
    if (var_446) {
        // wp.atomic_min(bad_particle, 0, p)                                                  <L 397>
        // var_448 = wp::atomic_min(var_bad_particle, var_447, var_0);
    }
    //---------
    // reverse
    if (var_446) {
        wp::adj_atomic_min(var_bad_particle, var_447, var_0, adj_bad_particle, adj_447, adj_0, adj_448);
        // adj: wp.atomic_min(bad_particle, 0, p)                                             <L 397>
    }
    if (var_445) {
    }
    // adj: if not (finite and inside):                                                       <L 396>
    if (var_426) {
        adj_grid.length_y += adj_442;
        wp::adj_extract(var_402, var_440, adj_402, adj_440, adj_441);
    }
    if (var_426) {
        wp::adj_extract(var_402, var_436, adj_402, adj_436, adj_437);
    }
    if (var_426) {
        adj_grid.length_x += adj_433;
        wp::adj_extract(var_402, var_431, adj_402, adj_431, adj_432);
    }
    wp::adj_extract(var_402, var_427, adj_402, adj_427, adj_428);
    // adj: inside = x_new[0] >= 0.0 and x_new[0] <= grid.length_x and x_new[1] >= 0.0 and x_new[1] <= grid.length_y  <L 395>
    if (var_413) {
        wp::adj_extract(var_412, var_423, adj_412, adj_423, adj_424);
    }
    if (var_413) {
        wp::adj_extract(var_412, var_420, adj_412, adj_420, adj_421);
    }
    if (var_413) {
        wp::adj_extract(var_402, var_417, adj_402, adj_417, adj_418);
    }
    wp::adj_extract(var_402, var_414, adj_402, adj_414, adj_415);
    // adj: finite = wp.isfinite(x_new[0]) and wp.isfinite(x_new[1]) and wp.isfinite(new_sig[0]) and wp.isfinite(new_sig[1])  <L 394>
    wp::adj_where(var_408, var_410, var_405, adj_408, adj_410, adj_405, adj_412);
    if (var_408) {
        adj_particle_kernels__locals__constitutive_update_0(var_0, var_266, var_dt, var_411, var_stress, var_volume, adj_0, adj_266, adj_dt, adj_409, adj_stress, adj_volume, adj_410);
        wp::adj_address(var_scenes, var_8, adj_scenes, adj_8, adj_409);
        // adj: new_sig = constitutive_update(p, vel_grad, dt, scenes[s], stress, volume)     <L 392>
    }
    // adj: if with_stress == 1:                                                              <L 391>
    wp::adj_copy(var_406, adj_404, adj_405);
    wp::adj_address(var_stress, var_0, adj_stress, adj_0, adj_404);
    // adj: new_sig = stress[p]                                                               <L 390>
    wp::adj_array_store(var_x, var_0, var_402, adj_x, adj_0, adj_402);
    // adj: x[p] = x_new                                                                      <L 389>
    wp::adj_array_store(var_v, var_0, var_403, adj_v, adj_0, adj_403);
    // adj: v[p] = vp                                                                         <L 388>
    wp::adj_where(var_378, var_401, var_377, adj_378, adj_401, adj_377, adj_403);
    wp::adj_where(var_378, var_393, var_376, adj_378, adj_393, adj_376, adj_402);
    if (var_378) {
        wp::adj_vec_t(var_396, var_400, adj_396, adj_400, adj_401);
        wp::adj_min(var_398, var_399, adj_398, adj_399, adj_400);
        wp::adj_extract(var_377, var_397, adj_377, adj_397, adj_398);
        wp::adj_extract(var_377, var_395, adj_377, adj_395, adj_396);
        // adj: vp = wp.vec2(vp[0], wp.min(vp[1], 0.0))                                       <L 387>
        wp::adj_vec_t(var_391, var_394, adj_391, adj_392, adj_393);
        adj_grid.length_y += adj_392;
        wp::adj_extract(var_376, var_390, adj_376, adj_390, adj_391);
        // adj: x_new = wp.vec2(x_new[0], grid.length_y)                                      <L 386>
    }
    if (var_378) {
        wp::adj_add(var_388, var_303, adj_386, adj_303, adj_387);
        adj_grid.length_y += adj_386;
        wp::adj_extract(var_376, var_384, adj_376, adj_384, adj_385);
    }
    adj_grid.length_y += adj_381;
    wp::adj_extract(var_376, var_379, adj_376, adj_379, adj_380);
    // adj: if x_new[1] > grid.length_y and x_new[1] < grid.length_y + slack:                 <L 385>
    wp::adj_where(var_356, var_375, var_355, adj_356, adj_375, adj_355, adj_377);
    wp::adj_where(var_356, var_368, var_354, adj_356, adj_368, adj_354, adj_376);
    if (var_356) {
        wp::adj_vec_t(var_370, var_374, adj_370, adj_374, adj_375);
        wp::adj_max(var_372, var_373, adj_372, adj_373, adj_374);
        wp::adj_extract(var_355, var_371, adj_355, adj_371, adj_372);
        wp::adj_extract(var_355, var_369, adj_355, adj_369, adj_370);
        // adj: vp = wp.vec2(vp[0], wp.max(vp[1], 0.0))                                       <L 384>
        wp::adj_vec_t(var_366, var_367, adj_366, adj_367, adj_368);
        wp::adj_extract(var_354, var_365, adj_354, adj_365, adj_366);
        // adj: x_new = wp.vec2(x_new[0], 0.0)                                                <L 383>
    }
    if (var_356) {
        wp::adj_neg(var_303, adj_303, adj_363);
        wp::adj_extract(var_354, var_361, adj_354, adj_361, adj_362);
    }
    wp::adj_extract(var_354, var_357, adj_354, adj_357, adj_358);
    // adj: if x_new[1] < 0.0 and x_new[1] > -slack:                                          <L 382>
    wp::adj_where(var_330, var_353, var_329, adj_330, adj_353, adj_329, adj_355);
    wp::adj_where(var_330, var_345, var_328, adj_330, adj_345, adj_328, adj_354);
    if (var_330) {
        wp::adj_vec_t(var_350, var_352, adj_350, adj_352, adj_353);
        wp::adj_extract(var_329, var_351, adj_329, adj_351, adj_352);
        wp::adj_min(var_348, var_349, adj_348, adj_349, adj_350);
        wp::adj_extract(var_329, var_347, adj_329, adj_347, adj_348);
        // adj: vp = wp.vec2(wp.min(vp[0], 0.0), vp[1])                                       <L 381>
        wp::adj_vec_t(var_346, var_344, adj_342, adj_344, adj_345);
        wp::adj_extract(var_328, var_343, adj_328, adj_343, adj_344);
        adj_grid.length_x += adj_342;
        // adj: x_new = wp.vec2(grid.length_x, x_new[1])                                      <L 380>
    }
    if (var_330) {
        wp::adj_add(var_340, var_303, adj_338, adj_303, adj_339);
        adj_grid.length_x += adj_338;
        wp::adj_extract(var_328, var_336, adj_328, adj_336, adj_337);
    }
    adj_grid.length_x += adj_333;
    wp::adj_extract(var_328, var_331, adj_328, adj_331, adj_332);
    // adj: if x_new[0] > grid.length_x and x_new[0] < grid.length_x + slack:                 <L 379>
    wp::adj_where(var_308, var_327, var_306, adj_308, adj_327, adj_306, adj_329);
    wp::adj_where(var_308, var_320, var_300, adj_308, adj_320, adj_300, adj_328);
    if (var_308) {
        wp::adj_vec_t(var_324, var_326, adj_324, adj_326, adj_327);
        wp::adj_extract(var_306, var_325, adj_306, adj_325, adj_326);
        wp::adj_max(var_322, var_323, adj_322, adj_323, adj_324);
        wp::adj_extract(var_306, var_321, adj_306, adj_321, adj_322);
        // adj: vp = wp.vec2(wp.max(vp[0], 0.0), vp[1])                                       <L 378>
        wp::adj_vec_t(var_317, var_319, adj_317, adj_319, adj_320);
        wp::adj_extract(var_300, var_318, adj_300, adj_318, adj_319);
        // adj: x_new = wp.vec2(0.0, x_new[1])                                                <L 377>
    }
    if (var_308) {
        wp::adj_neg(var_303, adj_303, adj_315);
        wp::adj_extract(var_300, var_313, adj_300, adj_313, adj_314);
    }
    wp::adj_extract(var_300, var_309, adj_300, adj_309, adj_310);
    // adj: if x_new[0] < 0.0 and x_new[0] > -slack:                                          <L 376>
    wp::adj_copy(var_307, adj_305, adj_306);
    wp::adj_address(var_v, var_0, adj_v, adj_0, adj_305);
    // adj: vp = v[p]                                                                         <L 375>
    wp::adj_mul(var_301, var_304, adj_301, adj_302, adj_303);
    adj_grid.dx += adj_302;
    // adj: slack = 0.5 * grid.dx                                                             <L 374>
    wp::adj_add(var_11, var_299, adj_11, adj_299, adj_300);
    wp::adj_mul(var_dt, var_259, adj_dt, adj_259, adj_299);
    // adj: x_new = xp + dt * v_pic                                                           <L 371>
    if (!var_272) {
        wp::adj_array_store(var_v, var_0, var_298, adj_v, adj_0, adj_298);
        wp::adj_add(var_294, var_297, adj_294, adj_297, adj_298);
        wp::adj_mul(var_296, var_259, adj_296, adj_259, adj_297);
        wp::adj_sub(var_295, var_flip_ratio, adj_295, adj_flip_ratio, adj_296);
        wp::adj_mul(var_flip_ratio, var_292, adj_flip_ratio, adj_292, adj_294);
        wp::adj_add(var_293, var_264, adj_291, adj_264, adj_292);
        wp::adj_address(var_v, var_0, adj_v, adj_0, adj_291);
        // adj: v[p] = flip_ratio * (v[p] + dv) + (1.0 - flip_ratio) * v_pic                  <L 370>
    }
    if (var_272) {
        wp::adj_array_store(var_v, var_0, var_259, adj_v, adj_0, adj_259);
        // adj: v[p] = v_pic                                                                  <L 368>
        wp::adj_array_store(var_affine, var_0, var_290, adj_affine, adj_0, adj_290);
        wp::adj_mul(var_270, var_289, adj_270, adj_289, adj_290);
        // adj: affine[p] = b_mat * d_inv                                                     <L 367>
        wp::adj_where(var_281, var_287, var_278, adj_281, adj_287, adj_278, adj_289);
        if (var_281) {
            wp::adj_mul(var_284, var_288, adj_284, adj_286, adj_287);
            adj_grid.inv_dx += adj_286;
            wp::adj_mul(var_282, var_285, adj_282, adj_283, adj_284);
            adj_grid.inv_dx += adj_283;
            // adj: d_inv = 3.0 * grid.inv_dx * grid.inv_dx                                   <L 366>
        }
        // adj: if SHAPE == LINEAR:                                                           <L 365>
        wp::adj_mul(var_275, var_279, adj_275, adj_277, adj_278);
        adj_grid.inv_dx += adj_277;
        wp::adj_mul(var_273, var_276, adj_273, adj_274, adj_275);
        adj_grid.inv_dx += adj_274;
        // adj: d_inv = 4.0 * grid.inv_dx * grid.inv_dx                                       <L 364>
    }
    // adj: if apic == 1:                                                                     <L 362>
    wp::adj_add(var_215, var_269, adj_215, adj_269, adj_270);
    wp::adj_mul(var_223, var_268, adj_223, adj_268, adj_269);
    wp::adj_outer(var_242, var_267, adj_242, adj_267, adj_268);
    wp::adj_sub(var_256, var_11, adj_256, adj_11, adj_267);
    // adj: b_mat = b_mat + w * wp.outer(vi, xi - xp)                                         <L 361>
    wp::adj_add(var_211, var_265, adj_211, adj_265, adj_266);
    wp::adj_outer(var_242, var_236, adj_242, adj_236, adj_265);
    // adj: vel_grad = vel_grad + wp.outer(vi, grad)                                          <L 360>
    wp::adj_add(var_209, var_263, adj_209, adj_263, adj_264);
    wp::adj_mul(var_223, var_261, adj_223, adj_261, adj_263);
    wp::adj_sub(var_242, var_262, adj_242, adj_260, adj_261);
    wp::adj_address(var_grid_v_old, var_240, adj_grid_v_old, adj_240, adj_260);
    // adj: dv = dv + w * (vi - grid_v_old[idx])                                              <L 359>
    wp::adj_add(var_204, var_258, adj_204, adj_258, adj_259);
    wp::adj_mul(var_223, var_242, adj_223, adj_242, adj_258);
    // adj: v_pic = v_pic + w * vi                                                            <L 358>
    wp::adj_mul(var_254, var_257, adj_254, adj_255, adj_256);
    adj_grid.dx += adj_255;
    wp::adj_vec_t(var_248, var_253, adj_248, adj_253, adj_254);
    wp::adj_float(var_251, adj_251, adj_253);
    wp::adj_sub(var_249, var_252, adj_249, adj_250, adj_251);
    adj_grid.pad = adj_250;
    wp::adj_add(var_32, var_216, adj_32, adj_216, adj_249);
    wp::adj_float(var_246, adj_246, adj_248);
    wp::adj_sub(var_244, var_247, adj_244, adj_245, adj_246);
    adj_grid.pad = adj_245;
    wp::adj_add(var_29, var_160, adj_29, adj_160, adj_244);
    // adj: xi = wp.vec2(float(bx + a - grid.pad), float(by + b - grid.pad)) * grid.dx        <L 357>
    wp::adj_copy(var_243, adj_241, adj_242);
    wp::adj_address(var_grid_v, var_240, adj_grid_v, adj_240, adj_241);
    // adj: vi = grid_v[idx]                                                                  <L 356>
    adj_node_index_0(var_8, var_238, var_239, var_grid, adj_8, adj_238, adj_239, adj_grid, adj_240);
    wp::adj_add(var_32, var_216, adj_32, adj_216, adj_239);
    wp::adj_add(var_29, var_160, adj_29, adj_160, adj_238);
    // adj: idx = node_index(s, bx + a, by + b, grid)                                         <L 355>
    wp::adj_mul(var_234, var_237, adj_234, adj_235, adj_236);
    adj_grid.inv_dx += adj_235;
    wp::adj_vec_t(var_228, var_233, adj_228, adj_233, adj_234);
    wp::adj_mul(var_231, var_232, adj_231, adj_232, adj_233);
    wp::adj_extract(var_26, var_216, adj_26, adj_216, adj_232);
    wp::adj_extract(var_17, var_230, adj_17, adj_230, adj_231);
    wp::adj_add(var_160, var_229, adj_160, adj_229, adj_230);
    wp::adj_mul(var_224, var_227, adj_224, adj_227, adj_228);
    wp::adj_extract(var_20, var_226, adj_20, adj_226, adj_227);
    wp::adj_add(var_216, var_225, adj_216, adj_225, adj_226);
    wp::adj_extract(var_23, var_160, adj_23, adj_160, adj_224);
    // adj: grad = wp.vec2(gx[a] * wy[b + 1], wx[a + 1] * gy[b]) * grid.inv_dx                <L 354>
    wp::adj_mul(var_219, var_222, adj_219, adj_222, adj_223);
    wp::adj_extract(var_20, var_221, adj_20, adj_221, adj_222);
    wp::adj_add(var_216, var_220, adj_216, adj_220, adj_221);
    wp::adj_extract(var_17, var_218, adj_17, adj_218, adj_219);
    wp::adj_add(var_160, var_217, adj_160, adj_217, adj_218);
    // adj: w = wx[a + 1] * wy[b + 1]                                                         <L 353>
    wp::adj_add(var_159, var_214, adj_159, adj_214, adj_215);
    wp::adj_mul(var_168, var_213, adj_168, adj_213, adj_214);
    wp::adj_outer(var_187, var_212, adj_187, adj_212, adj_213);
    wp::adj_sub(var_201, var_11, adj_201, adj_11, adj_212);
    // adj: b_mat = b_mat + w * wp.outer(vi, xi - xp)                                         <L 361>
    wp::adj_add(var_155, var_210, adj_155, adj_210, adj_211);
    wp::adj_outer(var_187, var_181, adj_187, adj_181, adj_210);
    // adj: vel_grad = vel_grad + wp.outer(vi, grad)                                          <L 360>
    wp::adj_add(var_153, var_208, adj_153, adj_208, adj_209);
    wp::adj_mul(var_168, var_206, adj_168, adj_206, adj_208);
    wp::adj_sub(var_187, var_207, adj_187, adj_205, adj_206);
    wp::adj_address(var_grid_v_old, var_185, adj_grid_v_old, adj_185, adj_205);
    // adj: dv = dv + w * (vi - grid_v_old[idx])                                              <L 359>
    wp::adj_add(var_148, var_203, adj_148, adj_203, adj_204);
    wp::adj_mul(var_168, var_187, adj_168, adj_187, adj_203);
    // adj: v_pic = v_pic + w * vi                                                            <L 358>
    wp::adj_mul(var_199, var_202, adj_199, adj_200, adj_201);
    adj_grid.dx += adj_200;
    wp::adj_vec_t(var_193, var_198, adj_193, adj_198, adj_199);
    wp::adj_float(var_196, adj_196, adj_198);
    wp::adj_sub(var_194, var_197, adj_194, adj_195, adj_196);
    adj_grid.pad = adj_195;
    wp::adj_add(var_32, var_161, adj_32, adj_161, adj_194);
    wp::adj_float(var_191, adj_191, adj_193);
    wp::adj_sub(var_189, var_192, adj_189, adj_190, adj_191);
    adj_grid.pad = adj_190;
    wp::adj_add(var_29, var_160, adj_29, adj_160, adj_189);
    // adj: xi = wp.vec2(float(bx + a - grid.pad), float(by + b - grid.pad)) * grid.dx        <L 357>
    wp::adj_copy(var_188, adj_186, adj_187);
    wp::adj_address(var_grid_v, var_185, adj_grid_v, adj_185, adj_186);
    // adj: vi = grid_v[idx]                                                                  <L 356>
    adj_node_index_0(var_8, var_183, var_184, var_grid, adj_8, adj_183, adj_184, adj_grid, adj_185);
    wp::adj_add(var_32, var_161, adj_32, adj_161, adj_184);
    wp::adj_add(var_29, var_160, adj_29, adj_160, adj_183);
    // adj: idx = node_index(s, bx + a, by + b, grid)                                         <L 355>
    wp::adj_mul(var_179, var_182, adj_179, adj_180, adj_181);
    adj_grid.inv_dx += adj_180;
    wp::adj_vec_t(var_173, var_178, adj_173, adj_178, adj_179);
    wp::adj_mul(var_176, var_177, adj_176, adj_177, adj_178);
    wp::adj_extract(var_26, var_161, adj_26, adj_161, adj_177);
    wp::adj_extract(var_17, var_175, adj_17, adj_175, adj_176);
    wp::adj_add(var_160, var_174, adj_160, adj_174, adj_175);
    wp::adj_mul(var_169, var_172, adj_169, adj_172, adj_173);
    wp::adj_extract(var_20, var_171, adj_20, adj_171, adj_172);
    wp::adj_add(var_161, var_170, adj_161, adj_170, adj_171);
    wp::adj_extract(var_23, var_160, adj_23, adj_160, adj_169);
    // adj: grad = wp.vec2(gx[a] * wy[b + 1], wx[a + 1] * gy[b]) * grid.inv_dx                <L 354>
    wp::adj_mul(var_164, var_167, adj_164, adj_167, adj_168);
    wp::adj_extract(var_20, var_166, adj_20, adj_166, adj_167);
    wp::adj_add(var_161, var_165, adj_161, adj_165, adj_166);
    wp::adj_extract(var_17, var_163, adj_17, adj_163, adj_164);
    wp::adj_add(var_160, var_162, adj_160, adj_162, adj_163);
    // adj: w = wx[a + 1] * wy[b + 1]                                                         <L 353>
    // adj: for b in range(SUPPORT):                                                          <L 352>
    wp::adj_add(var_104, var_158, adj_104, adj_158, adj_159);
    wp::adj_mul(var_112, var_157, adj_112, adj_157, adj_158);
    wp::adj_outer(var_131, var_156, adj_131, adj_156, adj_157);
    wp::adj_sub(var_145, var_11, adj_145, adj_11, adj_156);
    // adj: b_mat = b_mat + w * wp.outer(vi, xi - xp)                                         <L 361>
    wp::adj_add(var_100, var_154, adj_100, adj_154, adj_155);
    wp::adj_outer(var_131, var_125, adj_131, adj_125, adj_154);
    // adj: vel_grad = vel_grad + wp.outer(vi, grad)                                          <L 360>
    wp::adj_add(var_98, var_152, adj_98, adj_152, adj_153);
    wp::adj_mul(var_112, var_150, adj_112, adj_150, adj_152);
    wp::adj_sub(var_131, var_151, adj_131, adj_149, adj_150);
    wp::adj_address(var_grid_v_old, var_129, adj_grid_v_old, adj_129, adj_149);
    // adj: dv = dv + w * (vi - grid_v_old[idx])                                              <L 359>
    wp::adj_add(var_93, var_147, adj_93, adj_147, adj_148);
    wp::adj_mul(var_112, var_131, adj_112, adj_131, adj_147);
    // adj: v_pic = v_pic + w * vi                                                            <L 358>
    wp::adj_mul(var_143, var_146, adj_143, adj_144, adj_145);
    adj_grid.dx += adj_144;
    wp::adj_vec_t(var_137, var_142, adj_137, adj_142, adj_143);
    wp::adj_float(var_140, adj_140, adj_142);
    wp::adj_sub(var_138, var_141, adj_138, adj_139, adj_140);
    adj_grid.pad = adj_139;
    wp::adj_add(var_32, var_105, adj_32, adj_105, adj_138);
    wp::adj_float(var_135, adj_135, adj_137);
    wp::adj_sub(var_133, var_136, adj_133, adj_134, adj_135);
    adj_grid.pad = adj_134;
    wp::adj_add(var_29, var_49, adj_29, adj_49, adj_133);
    // adj: xi = wp.vec2(float(bx + a - grid.pad), float(by + b - grid.pad)) * grid.dx        <L 357>
    wp::adj_copy(var_132, adj_130, adj_131);
    wp::adj_address(var_grid_v, var_129, adj_grid_v, adj_129, adj_130);
    // adj: vi = grid_v[idx]                                                                  <L 356>
    adj_node_index_0(var_8, var_127, var_128, var_grid, adj_8, adj_127, adj_128, adj_grid, adj_129);
    wp::adj_add(var_32, var_105, adj_32, adj_105, adj_128);
    wp::adj_add(var_29, var_49, adj_29, adj_49, adj_127);
    // adj: idx = node_index(s, bx + a, by + b, grid)                                         <L 355>
    wp::adj_mul(var_123, var_126, adj_123, adj_124, adj_125);
    adj_grid.inv_dx += adj_124;
    wp::adj_vec_t(var_117, var_122, adj_117, adj_122, adj_123);
    wp::adj_mul(var_120, var_121, adj_120, adj_121, adj_122);
    wp::adj_extract(var_26, var_105, adj_26, adj_105, adj_121);
    wp::adj_extract(var_17, var_119, adj_17, adj_119, adj_120);
    wp::adj_add(var_49, var_118, adj_49, adj_118, adj_119);
    wp::adj_mul(var_113, var_116, adj_113, adj_116, adj_117);
    wp::adj_extract(var_20, var_115, adj_20, adj_115, adj_116);
    wp::adj_add(var_105, var_114, adj_105, adj_114, adj_115);
    wp::adj_extract(var_23, var_49, adj_23, adj_49, adj_113);
    // adj: grad = wp.vec2(gx[a] * wy[b + 1], wx[a + 1] * gy[b]) * grid.inv_dx                <L 354>
    wp::adj_mul(var_108, var_111, adj_108, adj_111, adj_112);
    wp::adj_extract(var_20, var_110, adj_20, adj_110, adj_111);
    wp::adj_add(var_105, var_109, adj_105, adj_109, adj_110);
    wp::adj_extract(var_17, var_107, adj_17, adj_107, adj_108);
    wp::adj_add(var_49, var_106, adj_49, adj_106, adj_107);
    // adj: w = wx[a + 1] * wy[b + 1]                                                         <L 353>
    wp::adj_add(var_48, var_103, adj_48, adj_103, adj_104);
    wp::adj_mul(var_57, var_102, adj_57, adj_102, adj_103);
    wp::adj_outer(var_76, var_101, adj_76, adj_101, adj_102);
    wp::adj_sub(var_90, var_11, adj_90, adj_11, adj_101);
    // adj: b_mat = b_mat + w * wp.outer(vi, xi - xp)                                         <L 361>
    wp::adj_add(var_43, var_99, adj_43, adj_99, adj_100);
    wp::adj_outer(var_76, var_70, adj_76, adj_70, adj_99);
    // adj: vel_grad = vel_grad + wp.outer(vi, grad)                                          <L 360>
    wp::adj_add(var_38, var_97, adj_38, adj_97, adj_98);
    wp::adj_mul(var_57, var_95, adj_57, adj_95, adj_97);
    wp::adj_sub(var_76, var_96, adj_76, adj_94, adj_95);
    wp::adj_address(var_grid_v_old, var_74, adj_grid_v_old, adj_74, adj_94);
    // adj: dv = dv + w * (vi - grid_v_old[idx])                                              <L 359>
    wp::adj_add(var_35, var_92, adj_35, adj_92, adj_93);
    wp::adj_mul(var_57, var_76, adj_57, adj_76, adj_92);
    // adj: v_pic = v_pic + w * vi                                                            <L 358>
    wp::adj_mul(var_88, var_91, adj_88, adj_89, adj_90);
    adj_grid.dx += adj_89;
    wp::adj_vec_t(var_82, var_87, adj_82, adj_87, adj_88);
    wp::adj_float(var_85, adj_85, adj_87);
    wp::adj_sub(var_83, var_86, adj_83, adj_84, adj_85);
    adj_grid.pad = adj_84;
    wp::adj_add(var_32, var_50, adj_32, adj_50, adj_83);
    wp::adj_float(var_80, adj_80, adj_82);
    wp::adj_sub(var_78, var_81, adj_78, adj_79, adj_80);
    adj_grid.pad = adj_79;
    wp::adj_add(var_29, var_49, adj_29, adj_49, adj_78);
    // adj: xi = wp.vec2(float(bx + a - grid.pad), float(by + b - grid.pad)) * grid.dx        <L 357>
    wp::adj_copy(var_77, adj_75, adj_76);
    wp::adj_address(var_grid_v, var_74, adj_grid_v, adj_74, adj_75);
    // adj: vi = grid_v[idx]                                                                  <L 356>
    adj_node_index_0(var_8, var_72, var_73, var_grid, adj_8, adj_72, adj_73, adj_grid, adj_74);
    wp::adj_add(var_32, var_50, adj_32, adj_50, adj_73);
    wp::adj_add(var_29, var_49, adj_29, adj_49, adj_72);
    // adj: idx = node_index(s, bx + a, by + b, grid)                                         <L 355>
    wp::adj_mul(var_68, var_71, adj_68, adj_69, adj_70);
    adj_grid.inv_dx += adj_69;
    wp::adj_vec_t(var_62, var_67, adj_62, adj_67, adj_68);
    wp::adj_mul(var_65, var_66, adj_65, adj_66, adj_67);
    wp::adj_extract(var_26, var_50, adj_26, adj_50, adj_66);
    wp::adj_extract(var_17, var_64, adj_17, adj_64, adj_65);
    wp::adj_add(var_49, var_63, adj_49, adj_63, adj_64);
    wp::adj_mul(var_58, var_61, adj_58, adj_61, adj_62);
    wp::adj_extract(var_20, var_60, adj_20, adj_60, adj_61);
    wp::adj_add(var_50, var_59, adj_50, adj_59, adj_60);
    wp::adj_extract(var_23, var_49, adj_23, adj_49, adj_58);
    // adj: grad = wp.vec2(gx[a] * wy[b + 1], wx[a + 1] * gy[b]) * grid.inv_dx                <L 354>
    wp::adj_mul(var_53, var_56, adj_53, adj_56, adj_57);
    wp::adj_extract(var_20, var_55, adj_20, adj_55, adj_56);
    wp::adj_add(var_50, var_54, adj_50, adj_54, adj_55);
    wp::adj_extract(var_17, var_52, adj_17, adj_52, adj_53);
    wp::adj_add(var_49, var_51, adj_49, adj_51, adj_52);
    // adj: w = wx[a + 1] * wy[b + 1]                                                         <L 353>
    // adj: for b in range(SUPPORT):                                                          <L 352>
    // adj: for a in range(SUPPORT):                                                          <L 351>
    wp::adj_mat_t(var_44, var_45, var_46, var_47, adj_44, adj_45, adj_46, adj_47, adj_48);
    // adj: b_mat = wp.mat22(0.0, 0.0, 0.0, 0.0)                                              <L 350>
    wp::adj_mat_t(var_39, var_40, var_41, var_42, adj_39, adj_40, adj_41, adj_42, adj_43);
    // adj: vel_grad = wp.mat22(0.0, 0.0, 0.0, 0.0)                                           <L 349>
    wp::adj_vec_t(var_36, var_37, adj_36, adj_37, adj_38);
    // adj: dv = wp.vec2(0.0, 0.0)                                                            <L 348>
    wp::adj_vec_t(var_33, var_34, adj_33, adj_34, adj_35);
    // adj: v_pic = wp.vec2(0.0, 0.0)                                                         <L 347>
    wp::adj_extract(var_20, var_30, adj_20, adj_30, adj_31);
    // adj: by = int(wy[0])                                                                   <L 346>
    wp::adj_extract(var_17, var_27, adj_17, adj_27, adj_28);
    // adj: bx = int(wx[0])                                                                   <L 345>
    adj_shape_grads_0(var_25, var_16, adj_25, adj_16, adj_26);
    wp::adj_extract(var_13, var_24, adj_13, adj_24, adj_25);
    // adj: gy = shape_grads(fx[1], SHAPE)                                                    <L 344>
    adj_shape_grads_0(var_22, var_16, adj_22, adj_16, adj_23);
    wp::adj_extract(var_13, var_21, adj_13, adj_21, adj_22);
    // adj: gx = shape_grads(fx[0], SHAPE)                                                    <L 343>
    adj_shape_weights_0(var_19, var_16, adj_19, adj_16, adj_20);
    wp::adj_extract(var_13, var_18, adj_13, adj_18, adj_19);
    // adj: wy = shape_weights(fx[1], SHAPE)                                                  <L 342>
    adj_shape_weights_0(var_15, var_16, adj_15, adj_16, adj_17);
    wp::adj_extract(var_13, var_14, adj_13, adj_14, adj_15);
    // adj: wx = shape_weights(fx[0], SHAPE)                                                  <L 341>
    adj_grid_coord_0(var_11, var_grid, adj_11, adj_grid, adj_13);
    // adj: fx = grid_coord(xp, grid)                                                         <L 340>
    wp::adj_copy(var_12, adj_10, adj_11);
    wp::adj_address(var_x, var_0, adj_x, adj_0, adj_10);
    // adj: xp = x[p]                                                                         <L 339>
    wp::adj_copy(var_9, adj_7, adj_8);
    wp::adj_address(var_scene_of, var_0, adj_scene_of, adj_0, adj_7);
    // adj: s = scene_of[p]                                                                   <L 338>
    if (var_4) {
        label0:;
        // adj: return                                                                        <L 337>
        wp::adj_atomic_min(var_bad_particle, var_5, var_0, adj_bad_particle, adj_5, adj_0, adj_6);
        // adj: wp.atomic_min(bad_particle, 0, p)                                             <L 336>
    }
    adj_within_grid_0(var_3, var_grid, adj_1, adj_grid, adj_2);
    wp::adj_address(var_x, var_0, adj_x, adj_0, adj_1);
    // adj: if not within_grid(x[p], grid):                                                   <L 335>
    // adj: p = wp.tid()                                                                      <L 334>
    // adj: def g2p(                                                                          <L 316>
    return;
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void particle_kernels__locals__g2p_26a1a98d_cpu_forward_tasks(
    wp::launch_bounds_t<1> *dim,
    wp_args_particle_kernels__locals__g2p_26a1a98d *_wp_args)
{
    for (size_t task_index = 0; task_index < dim->size; ++task_index)
    {
        particle_kernels__locals__g2p_26a1a98d_cpu_kernel_forward<wp_linear_contiguous>(*dim, task_index, _wp_args);
    }
}

static WP_FORCEINLINE void particle_kernels__locals__g2p_26a1a98d_cpu_forward_dispatch(
    wp::launch_bounds_t<1> *dim,
    wp_args_particle_kernels__locals__g2p_26a1a98d *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    const bool wp_linear_contiguous = dim->coord_mult == 1 && ((_wp_args->scenes.strides[0] == (int)sizeof(SceneParams_cc0d9e86)) & (_wp_args->scene_of.strides[0] == (int)sizeof(wp::int32)) & (_wp_args->grid_v_old.strides[0] == (int)sizeof(wp::vec_t<2, wp::float32>)) & (_wp_args->grid_v.strides[0] == (int)sizeof(wp::vec_t<2, wp::float32>)) & (_wp_args->x.strides[0] == (int)sizeof(wp::vec_t<2, wp::float32>)) & (_wp_args->v.strides[0] == (int)sizeof(wp::vec_t<2, wp::float32>)) & (_wp_args->affine.strides[0] == (int)sizeof(wp::mat_t<2, 2, wp::float32>)) & (_wp_args->stress.strides[0] == (int)sizeof(wp::vec_t<4, wp::float32>)) & (_wp_args->volume.strides[0] == (int)sizeof(wp::float32)) & (_wp_args->bad_particle.strides[0] == (int)sizeof(wp::int32)));
    if (wp_linear_contiguous)
        particle_kernels__locals__g2p_26a1a98d_cpu_forward_tasks<true>(dim, _wp_args);
    else
        particle_kernels__locals__g2p_26a1a98d_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void particle_kernels__locals__g2p_26a1a98d_cpu_forward(
    wp::launch_bounds_t<1> *dim,
    wp_args_particle_kernels__locals__g2p_26a1a98d *_wp_args)
{
    particle_kernels__locals__g2p_26a1a98d_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void particle_kernels__locals__g2p_26a1a98d_cpu_backward_tasks(
    wp::launch_bounds_t<1> *dim,
    wp_args_particle_kernels__locals__g2p_26a1a98d *_wp_args,
    wp_args_particle_kernels__locals__g2p_26a1a98d *_wp_adj_args)
{
    for (size_t task_index = 0; task_index < dim->size; ++task_index)
    {
        particle_kernels__locals__g2p_26a1a98d_cpu_kernel_backward<wp_linear_contiguous>(
            *dim, task_index, _wp_args, _wp_adj_args);
    }
}

static WP_FORCEINLINE void particle_kernels__locals__g2p_26a1a98d_cpu_backward_dispatch(
    wp::launch_bounds_t<1> *dim,
    wp_args_particle_kernels__locals__g2p_26a1a98d *_wp_args,
    wp_args_particle_kernels__locals__g2p_26a1a98d *_wp_adj_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    const bool wp_linear_contiguous = dim->coord_mult == 1 && ((_wp_args->scenes.strides[0] == (int)sizeof(SceneParams_cc0d9e86)) & (_wp_adj_args->scenes.strides[0] == (int)sizeof(SceneParams_cc0d9e86)) & (_wp_args->scene_of.strides[0] == (int)sizeof(wp::int32)) & (_wp_adj_args->scene_of.strides[0] == (int)sizeof(wp::int32)) & (_wp_args->grid_v_old.strides[0] == (int)sizeof(wp::vec_t<2, wp::float32>)) & (_wp_adj_args->grid_v_old.strides[0] == (int)sizeof(wp::vec_t<2, wp::float32>)) & (_wp_args->grid_v.strides[0] == (int)sizeof(wp::vec_t<2, wp::float32>)) & (_wp_adj_args->grid_v.strides[0] == (int)sizeof(wp::vec_t<2, wp::float32>)) & (_wp_args->x.strides[0] == (int)sizeof(wp::vec_t<2, wp::float32>)) & (_wp_adj_args->x.strides[0] == (int)sizeof(wp::vec_t<2, wp::float32>)) & (_wp_args->v.strides[0] == (int)sizeof(wp::vec_t<2, wp::float32>)) & (_wp_adj_args->v.strides[0] == (int)sizeof(wp::vec_t<2, wp::float32>)) & (_wp_args->affine.strides[0] == (int)sizeof(wp::mat_t<2, 2, wp::float32>)) & (_wp_adj_args->affine.strides[0] == (int)sizeof(wp::mat_t<2, 2, wp::float32>)) & (_wp_args->stress.strides[0] == (int)sizeof(wp::vec_t<4, wp::float32>)) & (_wp_adj_args->stress.strides[0] == (int)sizeof(wp::vec_t<4, wp::float32>)) & (_wp_args->volume.strides[0] == (int)sizeof(wp::float32)) & (_wp_adj_args->volume.strides[0] == (int)sizeof(wp::float32)) & (_wp_args->bad_particle.strides[0] == (int)sizeof(wp::int32)) & (_wp_adj_args->bad_particle.strides[0] == (int)sizeof(wp::int32)));
    if (wp_linear_contiguous)
        particle_kernels__locals__g2p_26a1a98d_cpu_backward_tasks<true>(dim, _wp_args, _wp_adj_args);
    else
        particle_kernels__locals__g2p_26a1a98d_cpu_backward_tasks<false>(dim, _wp_args, _wp_adj_args);
}

extern "C" {

WP_API void particle_kernels__locals__g2p_26a1a98d_cpu_backward(
    wp::launch_bounds_t<1> *dim,
    wp_args_particle_kernels__locals__g2p_26a1a98d *_wp_args,
    wp_args_particle_kernels__locals__g2p_26a1a98d *_wp_adj_args)
{
    particle_kernels__locals__g2p_26a1a98d_cpu_backward_dispatch(dim, _wp_args, _wp_adj_args);
}

} // extern C

struct wp_args_particle_kernels__locals__stress_and_force_3062ac63 {
    GridSpec_2badfcc9 grid;
    wp::array_t<SceneParams_cc0d9e86> scenes;
    wp::array_t<wp::int32> scene_of;
    wp::float32 dt;
    wp::float32 gravity_scale;
    wp::array_t<wp::vec_t<2, wp::float32>> grid_v;
    wp::array_t<wp::vec_t<2, wp::float32>> x;
    wp::array_t<wp::vec_t<4, wp::float32>> stress;
    wp::array_t<wp::float32> volume;
    wp::array_t<wp::float32> mass;
    wp::array_t<wp::vec_t<2, wp::float32>> grid_f;
};


template <bool wp_linear_contiguous>
static void particle_kernels__locals__stress_and_force_3062ac63_cpu_kernel_forward(
    wp::launch_bounds_t<1> dim,
    size_t task_index,
    wp_args_particle_kernels__locals__stress_and_force_3062ac63 *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;
    wp_args_particle_kernels__locals__stress_and_force_3062ac63 wp_contiguous_args;
    if constexpr (wp_linear_contiguous)
    {
        wp_contiguous_args = *_wp_args;
        wp_contiguous_args.scenes.strides[0] = sizeof(SceneParams_cc0d9e86);
        wp_contiguous_args.scene_of.strides[0] = sizeof(wp::int32);
        wp_contiguous_args.grid_v.strides[0] = sizeof(wp::vec_t<2, wp::float32>);
        wp_contiguous_args.x.strides[0] = sizeof(wp::vec_t<2, wp::float32>);
        wp_contiguous_args.stress.strides[0] = sizeof(wp::vec_t<4, wp::float32>);
        wp_contiguous_args.volume.strides[0] = sizeof(wp::float32);
        wp_contiguous_args.mass.strides[0] = sizeof(wp::float32);
        wp_contiguous_args.grid_f.strides[0] = sizeof(wp::vec_t<2, wp::float32>);
        _wp_args = &wp_contiguous_args;
    }
    //---------
    // argument vars
    GridSpec_2badfcc9 var_grid = _wp_args->grid;
    wp::array_t<SceneParams_cc0d9e86> var_scenes = _wp_args->scenes;
    wp::array_t<wp::int32> var_scene_of = _wp_args->scene_of;
    wp::float32 var_dt = _wp_args->dt;
    wp::float32 var_gravity_scale = _wp_args->gravity_scale;
    wp::array_t<wp::vec_t<2, wp::float32>> var_grid_v = _wp_args->grid_v;
    wp::array_t<wp::vec_t<2, wp::float32>> var_x = _wp_args->x;
    wp::array_t<wp::vec_t<4, wp::float32>> var_stress = _wp_args->stress;
    wp::array_t<wp::float32> var_volume = _wp_args->volume;
    wp::array_t<wp::float32> var_mass = _wp_args->mass;
    wp::array_t<wp::vec_t<2, wp::float32>> var_grid_f = _wp_args->grid_f;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::vec_t<2, wp::float32>* var_1;
    bool var_2;
    wp::vec_t<2, wp::float32> var_3;
    bool var_4;
    wp::int32* var_5;
    wp::int32 var_6;
    wp::int32 var_7;
    wp::vec_t<2, wp::float32>* var_8;
    wp::vec_t<2, wp::float32> var_9;
    wp::vec_t<2, wp::float32> var_10;
    SceneParams_cc0d9e86* var_11;
    SceneParams_cc0d9e86 var_12;
    SceneParams_cc0d9e86 var_13;
    wp::mat_t<2, 2, wp::float32> var_14;
    wp::vec_t<4, wp::float32> var_15;
    wp::vec_t<2, wp::float32>* var_16;
    wp::vec_t<2, wp::float32> var_17;
    wp::vec_t<2, wp::float32> var_18;
    wp::vec_t<2, wp::float32> var_19;
    const wp::int32 var_20 = 0;
    wp::float32 var_21;
    const wp::int32 var_22 = 0;
    wp::vec_t<4, wp::float32> var_23;
    const wp::int32 var_24 = 1;
    wp::float32 var_25;
    wp::vec_t<4, wp::float32> var_26;
    const wp::int32 var_27 = 0;
    wp::float32 var_28;
    wp::vec_t<3, wp::float32> var_29;
    const wp::int32 var_30 = 1;
    wp::float32 var_31;
    wp::vec_t<3, wp::float32> var_32;
    const wp::int32 var_33 = 0;
    wp::float32 var_34;
    wp::int32 var_35;
    const wp::int32 var_36 = 0;
    wp::float32 var_37;
    wp::int32 var_38;
    const wp::int32 var_39 = 0;
    wp::float32 var_40;
    const wp::int32 var_41 = 2;
    wp::float32 var_42;
    const wp::int32 var_43 = 2;
    wp::float32 var_44;
    const wp::int32 var_45 = 1;
    wp::float32 var_46;
    wp::mat_t<2, 2, wp::float32> var_47;
    wp::float32* var_48;
    wp::float32 var_49;
    wp::float32 var_50;
    wp::float32* var_51;
    wp::float32 var_52;
    wp::float32 var_53;
    const wp::int32 var_54 = 0;
    const wp::int32 var_55 = 0;
    const wp::int32 var_56 = 1;
    wp::int32 var_57;
    wp::float32 var_58;
    const wp::int32 var_59 = 1;
    wp::int32 var_60;
    wp::float32 var_61;
    wp::float32 var_62;
    wp::float32 var_63;
    const wp::int32 var_64 = 1;
    wp::int32 var_65;
    wp::float32 var_66;
    wp::float32 var_67;
    const wp::int32 var_68 = 1;
    wp::int32 var_69;
    wp::float32 var_70;
    wp::float32 var_71;
    wp::float32 var_72;
    wp::vec_t<2, wp::float32> var_73;
    wp::float32* var_74;
    wp::vec_t<2, wp::float32> var_75;
    wp::float32 var_76;
    wp::int32 var_77;
    wp::int32 var_78;
    wp::int32 var_79;
    wp::float32 var_80;
    wp::vec_t<2, wp::float32> var_81;
    wp::vec_t<2, wp::float32> var_82;
    wp::float32 var_83;
    wp::vec_t<2, wp::float32> var_84;
    wp::vec_t<2, wp::float32> var_85;
    wp::vec_t<2, wp::float32> var_86;
    const wp::int32 var_87 = 1;
    const wp::int32 var_88 = 1;
    wp::int32 var_89;
    wp::float32 var_90;
    const wp::int32 var_91 = 1;
    wp::int32 var_92;
    wp::float32 var_93;
    wp::float32 var_94;
    wp::float32 var_95;
    const wp::int32 var_96 = 1;
    wp::int32 var_97;
    wp::float32 var_98;
    wp::float32 var_99;
    const wp::int32 var_100 = 1;
    wp::int32 var_101;
    wp::float32 var_102;
    wp::float32 var_103;
    wp::float32 var_104;
    wp::vec_t<2, wp::float32> var_105;
    wp::float32* var_106;
    wp::vec_t<2, wp::float32> var_107;
    wp::float32 var_108;
    wp::int32 var_109;
    wp::int32 var_110;
    wp::int32 var_111;
    wp::float32 var_112;
    wp::vec_t<2, wp::float32> var_113;
    wp::vec_t<2, wp::float32> var_114;
    wp::float32 var_115;
    wp::vec_t<2, wp::float32> var_116;
    wp::vec_t<2, wp::float32> var_117;
    wp::vec_t<2, wp::float32> var_118;
    const wp::int32 var_119 = 1;
    const wp::int32 var_120 = 0;
    const wp::int32 var_121 = 1;
    wp::int32 var_122;
    wp::float32 var_123;
    const wp::int32 var_124 = 1;
    wp::int32 var_125;
    wp::float32 var_126;
    wp::float32 var_127;
    wp::float32 var_128;
    const wp::int32 var_129 = 1;
    wp::int32 var_130;
    wp::float32 var_131;
    wp::float32 var_132;
    const wp::int32 var_133 = 1;
    wp::int32 var_134;
    wp::float32 var_135;
    wp::float32 var_136;
    wp::float32 var_137;
    wp::vec_t<2, wp::float32> var_138;
    wp::float32* var_139;
    wp::vec_t<2, wp::float32> var_140;
    wp::float32 var_141;
    wp::int32 var_142;
    wp::int32 var_143;
    wp::int32 var_144;
    wp::float32 var_145;
    wp::vec_t<2, wp::float32> var_146;
    wp::vec_t<2, wp::float32> var_147;
    wp::float32 var_148;
    wp::vec_t<2, wp::float32> var_149;
    wp::vec_t<2, wp::float32> var_150;
    wp::vec_t<2, wp::float32> var_151;
    const wp::int32 var_152 = 1;
    const wp::int32 var_153 = 1;
    wp::int32 var_154;
    wp::float32 var_155;
    const wp::int32 var_156 = 1;
    wp::int32 var_157;
    wp::float32 var_158;
    wp::float32 var_159;
    wp::float32 var_160;
    const wp::int32 var_161 = 1;
    wp::int32 var_162;
    wp::float32 var_163;
    wp::float32 var_164;
    const wp::int32 var_165 = 1;
    wp::int32 var_166;
    wp::float32 var_167;
    wp::float32 var_168;
    wp::float32 var_169;
    wp::vec_t<2, wp::float32> var_170;
    wp::float32* var_171;
    wp::vec_t<2, wp::float32> var_172;
    wp::float32 var_173;
    wp::int32 var_174;
    wp::int32 var_175;
    wp::int32 var_176;
    wp::float32 var_177;
    wp::vec_t<2, wp::float32> var_178;
    wp::vec_t<2, wp::float32> var_179;
    wp::float32 var_180;
    wp::vec_t<2, wp::float32> var_181;
    wp::vec_t<2, wp::float32> var_182;
    wp::vec_t<2, wp::float32> var_183;
    //---------
    // forward
    // def stress_and_force(                                                                  <L 273>
    // p = wp.tid()                                                                           <L 290>
    var_0 = builtin_tid1d();
    // if not within_grid(x[p], grid):                                                        <L 291>
    var_1 = wp::address(var_x, var_0);
    var_3 = wp::load(var_1);
    var_2 = within_grid_0(var_3, var_grid);
    var_4 = wp::unot(var_2);
    if (var_4) {
        // return                                                                             <L 292>
        return;
    }
    // s = scene_of[p]                                                                        <L 293>
    var_5 = wp::address(var_scene_of, var_0);
    var_7 = wp::load(var_5);
    var_6 = wp::copy(var_7);
    // xp = x[p]                                                                              <L 294>
    var_8 = wp::address(var_x, var_0);
    var_10 = wp::load(var_8);
    var_9 = wp::copy(var_10);
    // sp = scenes[s]                                                                         <L 295>
    var_11 = wp::address(var_scenes, var_6);
    var_13 = wp::load(var_11);
    var_12 = wp::copy(var_13);
    // new_sig = constitutive_update(p, velocity_gradient(p, s, xp, grid, grid_v), dt, sp, stress, volume)       <L 296>
    var_14 = particle_kernels__locals__velocity_gradient_0(var_0, var_6, var_9, var_grid, var_grid_v);
    var_15 = particle_kernels__locals__constitutive_update_0(var_0, var_14, var_dt, var_12, var_stress, var_volume);
    // g = sp.gravity * gravity_scale                                                         <L 297>
    var_16 = &((var_12).gravity);
    var_18 = wp::load(var_16);
    var_17 = wp::mul(var_18, var_gravity_scale);
    // fx = grid_coord(xp, grid)                                                              <L 298>
    var_19 = grid_coord_0(var_9, var_grid);
    // wx = shape_weights(fx[0], SHAPE)                                                       <L 299>
    var_21 = wp::extract(var_19, var_20);
    var_23 = shape_weights_0(var_21, var_22);
    // wy = shape_weights(fx[1], SHAPE)                                                       <L 300>
    var_25 = wp::extract(var_19, var_24);
    var_26 = shape_weights_0(var_25, var_22);
    // gx = shape_grads(fx[0], SHAPE)                                                         <L 301>
    var_28 = wp::extract(var_19, var_27);
    var_29 = shape_grads_0(var_28, var_22);
    // gy = shape_grads(fx[1], SHAPE)                                                         <L 302>
    var_31 = wp::extract(var_19, var_30);
    var_32 = shape_grads_0(var_31, var_22);
    // bx = int(wx[0])                                                                        <L 303>
    var_34 = wp::extract(var_23, var_33);
    var_35 = wp::int(var_34);
    // by = int(wy[0])                                                                        <L 304>
    var_37 = wp::extract(var_26, var_36);
    var_38 = wp::int(var_37);
    // sig = wp.mat22(new_sig[0], new_sig[2], new_sig[2], new_sig[1])                         <L 305>
    var_40 = wp::extract(var_15, var_39);
    var_42 = wp::extract(var_15, var_41);
    var_44 = wp::extract(var_15, var_43);
    var_46 = wp::extract(var_15, var_45);
    var_47 = wp::mat_t<2, 2, wp::float32>(var_40, var_42, var_44, var_46);
    // mp = mass[p]                                                                           <L 306>
    var_48 = wp::address(var_mass, var_0);
    var_50 = wp::load(var_48);
    var_49 = wp::copy(var_50);
    // vol = volume[p]                                                                        <L 307>
    var_51 = wp::address(var_volume, var_0);
    var_53 = wp::load(var_51);
    var_52 = wp::copy(var_53);
    // for a in range(SUPPORT):                                                               <L 308>
    // for b in range(SUPPORT):                                                               <L 309>
    // w = wx[a + 1] * wy[b + 1]                                                              <L 310>
    var_57 = wp::add(var_54, var_56);
    var_58 = wp::extract(var_23, var_57);
    var_60 = wp::add(var_55, var_59);
    var_61 = wp::extract(var_26, var_60);
    var_62 = wp::mul(var_58, var_61);
    // grad = wp.vec2(gx[a] * wy[b + 1], wx[a + 1] * gy[b]) * grid.inv_dx                     <L 311>
    var_63 = wp::extract(var_29, var_54);
    var_65 = wp::add(var_55, var_64);
    var_66 = wp::extract(var_26, var_65);
    var_67 = wp::mul(var_63, var_66);
    var_69 = wp::add(var_54, var_68);
    var_70 = wp::extract(var_23, var_69);
    var_71 = wp::extract(var_32, var_55);
    var_72 = wp::mul(var_70, var_71);
    var_73 = wp::vec_t<2, wp::float32>(var_67, var_72);
    var_74 = &((var_grid).inv_dx);
    var_76 = wp::load(var_74);
    var_75 = wp::mul(var_73, var_76);
    // wp.atomic_add(grid_f, node_index(s, bx + a, by + b, grid), -vol * (sig * grad) + w * mp * g)       <L 312>
    var_77 = wp::add(var_35, var_54);
    var_78 = wp::add(var_38, var_55);
    var_79 = node_index_0(var_6, var_77, var_78, var_grid);
    var_80 = wp::neg(var_52);
    var_81 = wp::mul(var_47, var_75);
    var_82 = wp::mul(var_80, var_81);
    var_83 = wp::mul(var_62, var_49);
    var_84 = wp::mul(var_83, var_17);
    var_85 = wp::add(var_82, var_84);
    var_86 = wp::atomic_add(var_grid_f, var_79, var_85);
    // w = wx[a + 1] * wy[b + 1]                                                              <L 310>
    var_89 = wp::add(var_54, var_88);
    var_90 = wp::extract(var_23, var_89);
    var_92 = wp::add(var_87, var_91);
    var_93 = wp::extract(var_26, var_92);
    var_94 = wp::mul(var_90, var_93);
    // grad = wp.vec2(gx[a] * wy[b + 1], wx[a + 1] * gy[b]) * grid.inv_dx                     <L 311>
    var_95 = wp::extract(var_29, var_54);
    var_97 = wp::add(var_87, var_96);
    var_98 = wp::extract(var_26, var_97);
    var_99 = wp::mul(var_95, var_98);
    var_101 = wp::add(var_54, var_100);
    var_102 = wp::extract(var_23, var_101);
    var_103 = wp::extract(var_32, var_87);
    var_104 = wp::mul(var_102, var_103);
    var_105 = wp::vec_t<2, wp::float32>(var_99, var_104);
    var_106 = &((var_grid).inv_dx);
    var_108 = wp::load(var_106);
    var_107 = wp::mul(var_105, var_108);
    // wp.atomic_add(grid_f, node_index(s, bx + a, by + b, grid), -vol * (sig * grad) + w * mp * g)       <L 312>
    var_109 = wp::add(var_35, var_54);
    var_110 = wp::add(var_38, var_87);
    var_111 = node_index_0(var_6, var_109, var_110, var_grid);
    var_112 = wp::neg(var_52);
    var_113 = wp::mul(var_47, var_107);
    var_114 = wp::mul(var_112, var_113);
    var_115 = wp::mul(var_94, var_49);
    var_116 = wp::mul(var_115, var_17);
    var_117 = wp::add(var_114, var_116);
    var_118 = wp::atomic_add(var_grid_f, var_111, var_117);
    // for b in range(SUPPORT):                                                               <L 309>
    // w = wx[a + 1] * wy[b + 1]                                                              <L 310>
    var_122 = wp::add(var_119, var_121);
    var_123 = wp::extract(var_23, var_122);
    var_125 = wp::add(var_120, var_124);
    var_126 = wp::extract(var_26, var_125);
    var_127 = wp::mul(var_123, var_126);
    // grad = wp.vec2(gx[a] * wy[b + 1], wx[a + 1] * gy[b]) * grid.inv_dx                     <L 311>
    var_128 = wp::extract(var_29, var_119);
    var_130 = wp::add(var_120, var_129);
    var_131 = wp::extract(var_26, var_130);
    var_132 = wp::mul(var_128, var_131);
    var_134 = wp::add(var_119, var_133);
    var_135 = wp::extract(var_23, var_134);
    var_136 = wp::extract(var_32, var_120);
    var_137 = wp::mul(var_135, var_136);
    var_138 = wp::vec_t<2, wp::float32>(var_132, var_137);
    var_139 = &((var_grid).inv_dx);
    var_141 = wp::load(var_139);
    var_140 = wp::mul(var_138, var_141);
    // wp.atomic_add(grid_f, node_index(s, bx + a, by + b, grid), -vol * (sig * grad) + w * mp * g)       <L 312>
    var_142 = wp::add(var_35, var_119);
    var_143 = wp::add(var_38, var_120);
    var_144 = node_index_0(var_6, var_142, var_143, var_grid);
    var_145 = wp::neg(var_52);
    var_146 = wp::mul(var_47, var_140);
    var_147 = wp::mul(var_145, var_146);
    var_148 = wp::mul(var_127, var_49);
    var_149 = wp::mul(var_148, var_17);
    var_150 = wp::add(var_147, var_149);
    var_151 = wp::atomic_add(var_grid_f, var_144, var_150);
    // w = wx[a + 1] * wy[b + 1]                                                              <L 310>
    var_154 = wp::add(var_119, var_153);
    var_155 = wp::extract(var_23, var_154);
    var_157 = wp::add(var_152, var_156);
    var_158 = wp::extract(var_26, var_157);
    var_159 = wp::mul(var_155, var_158);
    // grad = wp.vec2(gx[a] * wy[b + 1], wx[a + 1] * gy[b]) * grid.inv_dx                     <L 311>
    var_160 = wp::extract(var_29, var_119);
    var_162 = wp::add(var_152, var_161);
    var_163 = wp::extract(var_26, var_162);
    var_164 = wp::mul(var_160, var_163);
    var_166 = wp::add(var_119, var_165);
    var_167 = wp::extract(var_23, var_166);
    var_168 = wp::extract(var_32, var_152);
    var_169 = wp::mul(var_167, var_168);
    var_170 = wp::vec_t<2, wp::float32>(var_164, var_169);
    var_171 = &((var_grid).inv_dx);
    var_173 = wp::load(var_171);
    var_172 = wp::mul(var_170, var_173);
    // wp.atomic_add(grid_f, node_index(s, bx + a, by + b, grid), -vol * (sig * grad) + w * mp * g)       <L 312>
    var_174 = wp::add(var_35, var_119);
    var_175 = wp::add(var_38, var_152);
    var_176 = node_index_0(var_6, var_174, var_175, var_grid);
    var_177 = wp::neg(var_52);
    var_178 = wp::mul(var_47, var_172);
    var_179 = wp::mul(var_177, var_178);
    var_180 = wp::mul(var_159, var_49);
    var_181 = wp::mul(var_180, var_17);
    var_182 = wp::add(var_179, var_181);
    var_183 = wp::atomic_add(var_grid_f, var_176, var_182);
}



template <bool wp_linear_contiguous>
static void particle_kernels__locals__stress_and_force_3062ac63_cpu_kernel_backward(
    wp::launch_bounds_t<1> dim,
    size_t task_index,
    wp_args_particle_kernels__locals__stress_and_force_3062ac63 *_wp_args,
    wp_args_particle_kernels__locals__stress_and_force_3062ac63 *_wp_adj_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;
    wp_args_particle_kernels__locals__stress_and_force_3062ac63 wp_contiguous_args;
    wp_args_particle_kernels__locals__stress_and_force_3062ac63 wp_contiguous_adj_args;
    if constexpr (wp_linear_contiguous)
    {
        wp_contiguous_args = *_wp_args;
        wp_contiguous_adj_args = *_wp_adj_args;
        wp_contiguous_args.scenes.strides[0] = sizeof(SceneParams_cc0d9e86);
        wp_contiguous_adj_args.scenes.strides[0] = sizeof(SceneParams_cc0d9e86);
        wp_contiguous_args.scene_of.strides[0] = sizeof(wp::int32);
        wp_contiguous_adj_args.scene_of.strides[0] = sizeof(wp::int32);
        wp_contiguous_args.grid_v.strides[0] = sizeof(wp::vec_t<2, wp::float32>);
        wp_contiguous_adj_args.grid_v.strides[0] = sizeof(wp::vec_t<2, wp::float32>);
        wp_contiguous_args.x.strides[0] = sizeof(wp::vec_t<2, wp::float32>);
        wp_contiguous_adj_args.x.strides[0] = sizeof(wp::vec_t<2, wp::float32>);
        wp_contiguous_args.stress.strides[0] = sizeof(wp::vec_t<4, wp::float32>);
        wp_contiguous_adj_args.stress.strides[0] = sizeof(wp::vec_t<4, wp::float32>);
        wp_contiguous_args.volume.strides[0] = sizeof(wp::float32);
        wp_contiguous_adj_args.volume.strides[0] = sizeof(wp::float32);
        wp_contiguous_args.mass.strides[0] = sizeof(wp::float32);
        wp_contiguous_adj_args.mass.strides[0] = sizeof(wp::float32);
        wp_contiguous_args.grid_f.strides[0] = sizeof(wp::vec_t<2, wp::float32>);
        wp_contiguous_adj_args.grid_f.strides[0] = sizeof(wp::vec_t<2, wp::float32>);
        _wp_args = &wp_contiguous_args;
        _wp_adj_args = &wp_contiguous_adj_args;
    }
    //---------
    // argument vars
    GridSpec_2badfcc9 var_grid = _wp_args->grid;
    wp::array_t<SceneParams_cc0d9e86> var_scenes = _wp_args->scenes;
    wp::array_t<wp::int32> var_scene_of = _wp_args->scene_of;
    wp::float32 var_dt = _wp_args->dt;
    wp::float32 var_gravity_scale = _wp_args->gravity_scale;
    wp::array_t<wp::vec_t<2, wp::float32>> var_grid_v = _wp_args->grid_v;
    wp::array_t<wp::vec_t<2, wp::float32>> var_x = _wp_args->x;
    wp::array_t<wp::vec_t<4, wp::float32>> var_stress = _wp_args->stress;
    wp::array_t<wp::float32> var_volume = _wp_args->volume;
    wp::array_t<wp::float32> var_mass = _wp_args->mass;
    wp::array_t<wp::vec_t<2, wp::float32>> var_grid_f = _wp_args->grid_f;
    GridSpec_2badfcc9 adj_grid = _wp_adj_args->grid;
    wp::array_t<SceneParams_cc0d9e86> adj_scenes = _wp_adj_args->scenes;
    wp::array_t<wp::int32> adj_scene_of = _wp_adj_args->scene_of;
    wp::float32 adj_dt = _wp_adj_args->dt;
    wp::float32 adj_gravity_scale = _wp_adj_args->gravity_scale;
    wp::array_t<wp::vec_t<2, wp::float32>> adj_grid_v = _wp_adj_args->grid_v;
    wp::array_t<wp::vec_t<2, wp::float32>> adj_x = _wp_adj_args->x;
    wp::array_t<wp::vec_t<4, wp::float32>> adj_stress = _wp_adj_args->stress;
    wp::array_t<wp::float32> adj_volume = _wp_adj_args->volume;
    wp::array_t<wp::float32> adj_mass = _wp_adj_args->mass;
    wp::array_t<wp::vec_t<2, wp::float32>> adj_grid_f = _wp_adj_args->grid_f;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::vec_t<2, wp::float32>* var_1;
    bool var_2;
    wp::vec_t<2, wp::float32> var_3;
    bool var_4;
    wp::int32* var_5;
    wp::int32 var_6;
    wp::int32 var_7;
    wp::vec_t<2, wp::float32>* var_8;
    wp::vec_t<2, wp::float32> var_9;
    wp::vec_t<2, wp::float32> var_10;
    SceneParams_cc0d9e86* var_11;
    SceneParams_cc0d9e86 var_12;
    SceneParams_cc0d9e86 var_13;
    wp::mat_t<2, 2, wp::float32> var_14;
    wp::vec_t<4, wp::float32> var_15;
    wp::vec_t<2, wp::float32>* var_16;
    wp::vec_t<2, wp::float32> var_17;
    wp::vec_t<2, wp::float32> var_18;
    wp::vec_t<2, wp::float32> var_19;
    const wp::int32 var_20 = 0;
    wp::float32 var_21;
    const wp::int32 var_22 = 0;
    wp::vec_t<4, wp::float32> var_23;
    const wp::int32 var_24 = 1;
    wp::float32 var_25;
    wp::vec_t<4, wp::float32> var_26;
    const wp::int32 var_27 = 0;
    wp::float32 var_28;
    wp::vec_t<3, wp::float32> var_29;
    const wp::int32 var_30 = 1;
    wp::float32 var_31;
    wp::vec_t<3, wp::float32> var_32;
    const wp::int32 var_33 = 0;
    wp::float32 var_34;
    wp::int32 var_35;
    const wp::int32 var_36 = 0;
    wp::float32 var_37;
    wp::int32 var_38;
    const wp::int32 var_39 = 0;
    wp::float32 var_40;
    const wp::int32 var_41 = 2;
    wp::float32 var_42;
    const wp::int32 var_43 = 2;
    wp::float32 var_44;
    const wp::int32 var_45 = 1;
    wp::float32 var_46;
    wp::mat_t<2, 2, wp::float32> var_47;
    wp::float32* var_48;
    wp::float32 var_49;
    wp::float32 var_50;
    wp::float32* var_51;
    wp::float32 var_52;
    wp::float32 var_53;
    const wp::int32 var_54 = 0;
    const wp::int32 var_55 = 0;
    const wp::int32 var_56 = 1;
    wp::int32 var_57;
    wp::float32 var_58;
    const wp::int32 var_59 = 1;
    wp::int32 var_60;
    wp::float32 var_61;
    wp::float32 var_62;
    wp::float32 var_63;
    const wp::int32 var_64 = 1;
    wp::int32 var_65;
    wp::float32 var_66;
    wp::float32 var_67;
    const wp::int32 var_68 = 1;
    wp::int32 var_69;
    wp::float32 var_70;
    wp::float32 var_71;
    wp::float32 var_72;
    wp::vec_t<2, wp::float32> var_73;
    wp::float32* var_74;
    wp::vec_t<2, wp::float32> var_75;
    wp::float32 var_76;
    wp::int32 var_77;
    wp::int32 var_78;
    wp::int32 var_79;
    wp::float32 var_80;
    wp::vec_t<2, wp::float32> var_81;
    wp::vec_t<2, wp::float32> var_82;
    wp::float32 var_83;
    wp::vec_t<2, wp::float32> var_84;
    wp::vec_t<2, wp::float32> var_85;
    wp::vec_t<2, wp::float32> var_86;
    const wp::int32 var_87 = 1;
    const wp::int32 var_88 = 1;
    wp::int32 var_89;
    wp::float32 var_90;
    const wp::int32 var_91 = 1;
    wp::int32 var_92;
    wp::float32 var_93;
    wp::float32 var_94;
    wp::float32 var_95;
    const wp::int32 var_96 = 1;
    wp::int32 var_97;
    wp::float32 var_98;
    wp::float32 var_99;
    const wp::int32 var_100 = 1;
    wp::int32 var_101;
    wp::float32 var_102;
    wp::float32 var_103;
    wp::float32 var_104;
    wp::vec_t<2, wp::float32> var_105;
    wp::float32* var_106;
    wp::vec_t<2, wp::float32> var_107;
    wp::float32 var_108;
    wp::int32 var_109;
    wp::int32 var_110;
    wp::int32 var_111;
    wp::float32 var_112;
    wp::vec_t<2, wp::float32> var_113;
    wp::vec_t<2, wp::float32> var_114;
    wp::float32 var_115;
    wp::vec_t<2, wp::float32> var_116;
    wp::vec_t<2, wp::float32> var_117;
    wp::vec_t<2, wp::float32> var_118;
    const wp::int32 var_119 = 1;
    const wp::int32 var_120 = 0;
    const wp::int32 var_121 = 1;
    wp::int32 var_122;
    wp::float32 var_123;
    const wp::int32 var_124 = 1;
    wp::int32 var_125;
    wp::float32 var_126;
    wp::float32 var_127;
    wp::float32 var_128;
    const wp::int32 var_129 = 1;
    wp::int32 var_130;
    wp::float32 var_131;
    wp::float32 var_132;
    const wp::int32 var_133 = 1;
    wp::int32 var_134;
    wp::float32 var_135;
    wp::float32 var_136;
    wp::float32 var_137;
    wp::vec_t<2, wp::float32> var_138;
    wp::float32* var_139;
    wp::vec_t<2, wp::float32> var_140;
    wp::float32 var_141;
    wp::int32 var_142;
    wp::int32 var_143;
    wp::int32 var_144;
    wp::float32 var_145;
    wp::vec_t<2, wp::float32> var_146;
    wp::vec_t<2, wp::float32> var_147;
    wp::float32 var_148;
    wp::vec_t<2, wp::float32> var_149;
    wp::vec_t<2, wp::float32> var_150;
    wp::vec_t<2, wp::float32> var_151;
    const wp::int32 var_152 = 1;
    const wp::int32 var_153 = 1;
    wp::int32 var_154;
    wp::float32 var_155;
    const wp::int32 var_156 = 1;
    wp::int32 var_157;
    wp::float32 var_158;
    wp::float32 var_159;
    wp::float32 var_160;
    const wp::int32 var_161 = 1;
    wp::int32 var_162;
    wp::float32 var_163;
    wp::float32 var_164;
    const wp::int32 var_165 = 1;
    wp::int32 var_166;
    wp::float32 var_167;
    wp::float32 var_168;
    wp::float32 var_169;
    wp::vec_t<2, wp::float32> var_170;
    wp::float32* var_171;
    wp::vec_t<2, wp::float32> var_172;
    wp::float32 var_173;
    wp::int32 var_174;
    wp::int32 var_175;
    wp::int32 var_176;
    wp::float32 var_177;
    wp::vec_t<2, wp::float32> var_178;
    wp::vec_t<2, wp::float32> var_179;
    wp::float32 var_180;
    wp::vec_t<2, wp::float32> var_181;
    wp::vec_t<2, wp::float32> var_182;
    wp::vec_t<2, wp::float32> var_183;
    //---------
    // dual vars
    wp::int32 adj_0 = {};
    wp::vec_t<2, wp::float32> adj_1 = {};
    bool adj_2 = {};
    wp::vec_t<2, wp::float32> adj_3 = {};
    bool adj_4 = {};
    wp::int32 adj_5 = {};
    wp::int32 adj_6 = {};
    wp::int32 adj_7 = {};
    wp::vec_t<2, wp::float32> adj_8 = {};
    wp::vec_t<2, wp::float32> adj_9 = {};
    wp::vec_t<2, wp::float32> adj_10 = {};
    SceneParams_cc0d9e86 adj_11 = {};
    SceneParams_cc0d9e86 adj_12 = {};
    SceneParams_cc0d9e86 adj_13 = {};
    wp::mat_t<2, 2, wp::float32> adj_14 = {};
    wp::vec_t<4, wp::float32> adj_15 = {};
    wp::vec_t<2, wp::float32> adj_16 = {};
    wp::vec_t<2, wp::float32> adj_17 = {};
    wp::vec_t<2, wp::float32> adj_18 = {};
    wp::vec_t<2, wp::float32> adj_19 = {};
    wp::int32 adj_20 = {};
    wp::float32 adj_21 = {};
    wp::int32 adj_22 = {};
    wp::vec_t<4, wp::float32> adj_23 = {};
    wp::int32 adj_24 = {};
    wp::float32 adj_25 = {};
    wp::vec_t<4, wp::float32> adj_26 = {};
    wp::int32 adj_27 = {};
    wp::float32 adj_28 = {};
    wp::vec_t<3, wp::float32> adj_29 = {};
    wp::int32 adj_30 = {};
    wp::float32 adj_31 = {};
    wp::vec_t<3, wp::float32> adj_32 = {};
    wp::int32 adj_33 = {};
    wp::float32 adj_34 = {};
    wp::int32 adj_35 = {};
    wp::int32 adj_36 = {};
    wp::float32 adj_37 = {};
    wp::int32 adj_38 = {};
    wp::int32 adj_39 = {};
    wp::float32 adj_40 = {};
    wp::int32 adj_41 = {};
    wp::float32 adj_42 = {};
    wp::int32 adj_43 = {};
    wp::float32 adj_44 = {};
    wp::int32 adj_45 = {};
    wp::float32 adj_46 = {};
    wp::mat_t<2, 2, wp::float32> adj_47 = {};
    wp::float32 adj_48 = {};
    wp::float32 adj_49 = {};
    wp::float32 adj_50 = {};
    wp::float32 adj_51 = {};
    wp::float32 adj_52 = {};
    wp::float32 adj_53 = {};
    wp::int32 adj_54 = {};
    wp::int32 adj_55 = {};
    wp::int32 adj_56 = {};
    wp::int32 adj_57 = {};
    wp::float32 adj_58 = {};
    wp::int32 adj_59 = {};
    wp::int32 adj_60 = {};
    wp::float32 adj_61 = {};
    wp::float32 adj_62 = {};
    wp::float32 adj_63 = {};
    wp::int32 adj_64 = {};
    wp::int32 adj_65 = {};
    wp::float32 adj_66 = {};
    wp::float32 adj_67 = {};
    wp::int32 adj_68 = {};
    wp::int32 adj_69 = {};
    wp::float32 adj_70 = {};
    wp::float32 adj_71 = {};
    wp::float32 adj_72 = {};
    wp::vec_t<2, wp::float32> adj_73 = {};
    wp::float32 adj_74 = {};
    wp::vec_t<2, wp::float32> adj_75 = {};
    wp::float32 adj_76 = {};
    wp::int32 adj_77 = {};
    wp::int32 adj_78 = {};
    wp::int32 adj_79 = {};
    wp::float32 adj_80 = {};
    wp::vec_t<2, wp::float32> adj_81 = {};
    wp::vec_t<2, wp::float32> adj_82 = {};
    wp::float32 adj_83 = {};
    wp::vec_t<2, wp::float32> adj_84 = {};
    wp::vec_t<2, wp::float32> adj_85 = {};
    wp::vec_t<2, wp::float32> adj_86 = {};
    wp::int32 adj_87 = {};
    wp::int32 adj_88 = {};
    wp::int32 adj_89 = {};
    wp::float32 adj_90 = {};
    wp::int32 adj_91 = {};
    wp::int32 adj_92 = {};
    wp::float32 adj_93 = {};
    wp::float32 adj_94 = {};
    wp::float32 adj_95 = {};
    wp::int32 adj_96 = {};
    wp::int32 adj_97 = {};
    wp::float32 adj_98 = {};
    wp::float32 adj_99 = {};
    wp::int32 adj_100 = {};
    wp::int32 adj_101 = {};
    wp::float32 adj_102 = {};
    wp::float32 adj_103 = {};
    wp::float32 adj_104 = {};
    wp::vec_t<2, wp::float32> adj_105 = {};
    wp::float32 adj_106 = {};
    wp::vec_t<2, wp::float32> adj_107 = {};
    wp::float32 adj_108 = {};
    wp::int32 adj_109 = {};
    wp::int32 adj_110 = {};
    wp::int32 adj_111 = {};
    wp::float32 adj_112 = {};
    wp::vec_t<2, wp::float32> adj_113 = {};
    wp::vec_t<2, wp::float32> adj_114 = {};
    wp::float32 adj_115 = {};
    wp::vec_t<2, wp::float32> adj_116 = {};
    wp::vec_t<2, wp::float32> adj_117 = {};
    wp::vec_t<2, wp::float32> adj_118 = {};
    wp::int32 adj_119 = {};
    wp::int32 adj_120 = {};
    wp::int32 adj_121 = {};
    wp::int32 adj_122 = {};
    wp::float32 adj_123 = {};
    wp::int32 adj_124 = {};
    wp::int32 adj_125 = {};
    wp::float32 adj_126 = {};
    wp::float32 adj_127 = {};
    wp::float32 adj_128 = {};
    wp::int32 adj_129 = {};
    wp::int32 adj_130 = {};
    wp::float32 adj_131 = {};
    wp::float32 adj_132 = {};
    wp::int32 adj_133 = {};
    wp::int32 adj_134 = {};
    wp::float32 adj_135 = {};
    wp::float32 adj_136 = {};
    wp::float32 adj_137 = {};
    wp::vec_t<2, wp::float32> adj_138 = {};
    wp::float32 adj_139 = {};
    wp::vec_t<2, wp::float32> adj_140 = {};
    wp::float32 adj_141 = {};
    wp::int32 adj_142 = {};
    wp::int32 adj_143 = {};
    wp::int32 adj_144 = {};
    wp::float32 adj_145 = {};
    wp::vec_t<2, wp::float32> adj_146 = {};
    wp::vec_t<2, wp::float32> adj_147 = {};
    wp::float32 adj_148 = {};
    wp::vec_t<2, wp::float32> adj_149 = {};
    wp::vec_t<2, wp::float32> adj_150 = {};
    wp::vec_t<2, wp::float32> adj_151 = {};
    wp::int32 adj_152 = {};
    wp::int32 adj_153 = {};
    wp::int32 adj_154 = {};
    wp::float32 adj_155 = {};
    wp::int32 adj_156 = {};
    wp::int32 adj_157 = {};
    wp::float32 adj_158 = {};
    wp::float32 adj_159 = {};
    wp::float32 adj_160 = {};
    wp::int32 adj_161 = {};
    wp::int32 adj_162 = {};
    wp::float32 adj_163 = {};
    wp::float32 adj_164 = {};
    wp::int32 adj_165 = {};
    wp::int32 adj_166 = {};
    wp::float32 adj_167 = {};
    wp::float32 adj_168 = {};
    wp::float32 adj_169 = {};
    wp::vec_t<2, wp::float32> adj_170 = {};
    wp::float32 adj_171 = {};
    wp::vec_t<2, wp::float32> adj_172 = {};
    wp::float32 adj_173 = {};
    wp::int32 adj_174 = {};
    wp::int32 adj_175 = {};
    wp::int32 adj_176 = {};
    wp::float32 adj_177 = {};
    wp::vec_t<2, wp::float32> adj_178 = {};
    wp::vec_t<2, wp::float32> adj_179 = {};
    wp::float32 adj_180 = {};
    wp::vec_t<2, wp::float32> adj_181 = {};
    wp::vec_t<2, wp::float32> adj_182 = {};
    wp::vec_t<2, wp::float32> adj_183 = {};
    //---------
    // forward
    // def stress_and_force(                                                                  <L 273>
    // p = wp.tid()                                                                           <L 290>
    var_0 = builtin_tid1d();
    // if not within_grid(x[p], grid):                                                        <L 291>
    var_1 = wp::address(var_x, var_0);
    var_3 = wp::load(var_1);
    var_2 = within_grid_0(var_3, var_grid);
    var_4 = wp::unot(var_2);
    if (var_4) {
        // return                                                                             <L 292>
        goto label0;
    }
    // s = scene_of[p]                                                                        <L 293>
    var_5 = wp::address(var_scene_of, var_0);
    var_7 = wp::load(var_5);
    var_6 = wp::copy(var_7);
    // xp = x[p]                                                                              <L 294>
    var_8 = wp::address(var_x, var_0);
    var_10 = wp::load(var_8);
    var_9 = wp::copy(var_10);
    // sp = scenes[s]                                                                         <L 295>
    var_11 = wp::address(var_scenes, var_6);
    var_13 = wp::load(var_11);
    var_12 = wp::copy(var_13);
    // new_sig = constitutive_update(p, velocity_gradient(p, s, xp, grid, grid_v), dt, sp, stress, volume)       <L 296>
    var_14 = particle_kernels__locals__velocity_gradient_0(var_0, var_6, var_9, var_grid, var_grid_v);
    var_15 = particle_kernels__locals__constitutive_update_0(var_0, var_14, var_dt, var_12, var_stress, var_volume);
    // g = sp.gravity * gravity_scale                                                         <L 297>
    var_16 = &((var_12).gravity);
    var_18 = wp::load(var_16);
    var_17 = wp::mul(var_18, var_gravity_scale);
    // fx = grid_coord(xp, grid)                                                              <L 298>
    var_19 = grid_coord_0(var_9, var_grid);
    // wx = shape_weights(fx[0], SHAPE)                                                       <L 299>
    var_21 = wp::extract(var_19, var_20);
    var_23 = shape_weights_0(var_21, var_22);
    // wy = shape_weights(fx[1], SHAPE)                                                       <L 300>
    var_25 = wp::extract(var_19, var_24);
    var_26 = shape_weights_0(var_25, var_22);
    // gx = shape_grads(fx[0], SHAPE)                                                         <L 301>
    var_28 = wp::extract(var_19, var_27);
    var_29 = shape_grads_0(var_28, var_22);
    // gy = shape_grads(fx[1], SHAPE)                                                         <L 302>
    var_31 = wp::extract(var_19, var_30);
    var_32 = shape_grads_0(var_31, var_22);
    // bx = int(wx[0])                                                                        <L 303>
    var_34 = wp::extract(var_23, var_33);
    var_35 = wp::int(var_34);
    // by = int(wy[0])                                                                        <L 304>
    var_37 = wp::extract(var_26, var_36);
    var_38 = wp::int(var_37);
    // sig = wp.mat22(new_sig[0], new_sig[2], new_sig[2], new_sig[1])                         <L 305>
    var_40 = wp::extract(var_15, var_39);
    var_42 = wp::extract(var_15, var_41);
    var_44 = wp::extract(var_15, var_43);
    var_46 = wp::extract(var_15, var_45);
    var_47 = wp::mat_t<2, 2, wp::float32>(var_40, var_42, var_44, var_46);
    // mp = mass[p]                                                                           <L 306>
    var_48 = wp::address(var_mass, var_0);
    var_50 = wp::load(var_48);
    var_49 = wp::copy(var_50);
    // vol = volume[p]                                                                        <L 307>
    var_51 = wp::address(var_volume, var_0);
    var_53 = wp::load(var_51);
    var_52 = wp::copy(var_53);
    // for a in range(SUPPORT):                                                               <L 308>
    // for b in range(SUPPORT):                                                               <L 309>
    // w = wx[a + 1] * wy[b + 1]                                                              <L 310>
    var_57 = wp::add(var_54, var_56);
    var_58 = wp::extract(var_23, var_57);
    var_60 = wp::add(var_55, var_59);
    var_61 = wp::extract(var_26, var_60);
    var_62 = wp::mul(var_58, var_61);
    // grad = wp.vec2(gx[a] * wy[b + 1], wx[a + 1] * gy[b]) * grid.inv_dx                     <L 311>
    var_63 = wp::extract(var_29, var_54);
    var_65 = wp::add(var_55, var_64);
    var_66 = wp::extract(var_26, var_65);
    var_67 = wp::mul(var_63, var_66);
    var_69 = wp::add(var_54, var_68);
    var_70 = wp::extract(var_23, var_69);
    var_71 = wp::extract(var_32, var_55);
    var_72 = wp::mul(var_70, var_71);
    var_73 = wp::vec_t<2, wp::float32>(var_67, var_72);
    var_74 = &((var_grid).inv_dx);
    var_76 = wp::load(var_74);
    var_75 = wp::mul(var_73, var_76);
    // wp.atomic_add(grid_f, node_index(s, bx + a, by + b, grid), -vol * (sig * grad) + w * mp * g)       <L 312>
    var_77 = wp::add(var_35, var_54);
    var_78 = wp::add(var_38, var_55);
    var_79 = node_index_0(var_6, var_77, var_78, var_grid);
    var_80 = wp::neg(var_52);
    var_81 = wp::mul(var_47, var_75);
    var_82 = wp::mul(var_80, var_81);
    var_83 = wp::mul(var_62, var_49);
    var_84 = wp::mul(var_83, var_17);
    var_85 = wp::add(var_82, var_84);
    // var_86 = wp::atomic_add(var_grid_f, var_79, var_85);
    // w = wx[a + 1] * wy[b + 1]                                                              <L 310>
    var_89 = wp::add(var_54, var_88);
    var_90 = wp::extract(var_23, var_89);
    var_92 = wp::add(var_87, var_91);
    var_93 = wp::extract(var_26, var_92);
    var_94 = wp::mul(var_90, var_93);
    // grad = wp.vec2(gx[a] * wy[b + 1], wx[a + 1] * gy[b]) * grid.inv_dx                     <L 311>
    var_95 = wp::extract(var_29, var_54);
    var_97 = wp::add(var_87, var_96);
    var_98 = wp::extract(var_26, var_97);
    var_99 = wp::mul(var_95, var_98);
    var_101 = wp::add(var_54, var_100);
    var_102 = wp::extract(var_23, var_101);
    var_103 = wp::extract(var_32, var_87);
    var_104 = wp::mul(var_102, var_103);
    var_105 = wp::vec_t<2, wp::float32>(var_99, var_104);
    var_106 = &((var_grid).inv_dx);
    var_108 = wp::load(var_106);
    var_107 = wp::mul(var_105, var_108);
    // wp.atomic_add(grid_f, node_index(s, bx + a, by + b, grid), -vol * (sig * grad) + w * mp * g)       <L 312>
    var_109 = wp::add(var_35, var_54);
    var_110 = wp::add(var_38, var_87);
    var_111 = node_index_0(var_6, var_109, var_110, var_grid);
    var_112 = wp::neg(var_52);
    var_113 = wp::mul(var_47, var_107);
    var_114 = wp::mul(var_112, var_113);
    var_115 = wp::mul(var_94, var_49);
    var_116 = wp::mul(var_115, var_17);
    var_117 = wp::add(var_114, var_116);
    // var_118 = wp::atomic_add(var_grid_f, var_111, var_117);
    // for b in range(SUPPORT):                                                               <L 309>
    // w = wx[a + 1] * wy[b + 1]                                                              <L 310>
    var_122 = wp::add(var_119, var_121);
    var_123 = wp::extract(var_23, var_122);
    var_125 = wp::add(var_120, var_124);
    var_126 = wp::extract(var_26, var_125);
    var_127 = wp::mul(var_123, var_126);
    // grad = wp.vec2(gx[a] * wy[b + 1], wx[a + 1] * gy[b]) * grid.inv_dx                     <L 311>
    var_128 = wp::extract(var_29, var_119);
    var_130 = wp::add(var_120, var_129);
    var_131 = wp::extract(var_26, var_130);
    var_132 = wp::mul(var_128, var_131);
    var_134 = wp::add(var_119, var_133);
    var_135 = wp::extract(var_23, var_134);
    var_136 = wp::extract(var_32, var_120);
    var_137 = wp::mul(var_135, var_136);
    var_138 = wp::vec_t<2, wp::float32>(var_132, var_137);
    var_139 = &((var_grid).inv_dx);
    var_141 = wp::load(var_139);
    var_140 = wp::mul(var_138, var_141);
    // wp.atomic_add(grid_f, node_index(s, bx + a, by + b, grid), -vol * (sig * grad) + w * mp * g)       <L 312>
    var_142 = wp::add(var_35, var_119);
    var_143 = wp::add(var_38, var_120);
    var_144 = node_index_0(var_6, var_142, var_143, var_grid);
    var_145 = wp::neg(var_52);
    var_146 = wp::mul(var_47, var_140);
    var_147 = wp::mul(var_145, var_146);
    var_148 = wp::mul(var_127, var_49);
    var_149 = wp::mul(var_148, var_17);
    var_150 = wp::add(var_147, var_149);
    // var_151 = wp::atomic_add(var_grid_f, var_144, var_150);
    // w = wx[a + 1] * wy[b + 1]                                                              <L 310>
    var_154 = wp::add(var_119, var_153);
    var_155 = wp::extract(var_23, var_154);
    var_157 = wp::add(var_152, var_156);
    var_158 = wp::extract(var_26, var_157);
    var_159 = wp::mul(var_155, var_158);
    // grad = wp.vec2(gx[a] * wy[b + 1], wx[a + 1] * gy[b]) * grid.inv_dx                     <L 311>
    var_160 = wp::extract(var_29, var_119);
    var_162 = wp::add(var_152, var_161);
    var_163 = wp::extract(var_26, var_162);
    var_164 = wp::mul(var_160, var_163);
    var_166 = wp::add(var_119, var_165);
    var_167 = wp::extract(var_23, var_166);
    var_168 = wp::extract(var_32, var_152);
    var_169 = wp::mul(var_167, var_168);
    var_170 = wp::vec_t<2, wp::float32>(var_164, var_169);
    var_171 = &((var_grid).inv_dx);
    var_173 = wp::load(var_171);
    var_172 = wp::mul(var_170, var_173);
    // wp.atomic_add(grid_f, node_index(s, bx + a, by + b, grid), -vol * (sig * grad) + w * mp * g)       <L 312>
    var_174 = wp::add(var_35, var_119);
    var_175 = wp::add(var_38, var_152);
    var_176 = node_index_0(var_6, var_174, var_175, var_grid);
    var_177 = wp::neg(var_52);
    var_178 = wp::mul(var_47, var_172);
    var_179 = wp::mul(var_177, var_178);
    var_180 = wp::mul(var_159, var_49);
    var_181 = wp::mul(var_180, var_17);
    var_182 = wp::add(var_179, var_181);
    // var_183 = wp::atomic_add(var_grid_f, var_176, var_182);
    //---------
    // reverse
    wp::adj_atomic_add(var_grid_f, var_176, var_182, adj_grid_f, adj_176, adj_182, adj_183);
    wp::adj_add(var_179, var_181, adj_179, adj_181, adj_182);
    wp::adj_mul(var_180, var_17, adj_180, adj_17, adj_181);
    wp::adj_mul(var_159, var_49, adj_159, adj_49, adj_180);
    wp::adj_mul(var_177, var_178, adj_177, adj_178, adj_179);
    wp::adj_mul(var_47, var_172, adj_47, adj_172, adj_178);
    wp::adj_neg(var_52, adj_52, adj_177);
    adj_node_index_0(var_6, var_174, var_175, var_grid, adj_6, adj_174, adj_175, adj_grid, adj_176);
    wp::adj_add(var_38, var_152, adj_38, adj_152, adj_175);
    wp::adj_add(var_35, var_119, adj_35, adj_119, adj_174);
    // adj: wp.atomic_add(grid_f, node_index(s, bx + a, by + b, grid), -vol * (sig * grad) + w * mp * g)  <L 312>
    wp::adj_mul(var_170, var_173, adj_170, adj_171, adj_172);
    adj_grid.inv_dx += adj_171;
    wp::adj_vec_t(var_164, var_169, adj_164, adj_169, adj_170);
    wp::adj_mul(var_167, var_168, adj_167, adj_168, adj_169);
    wp::adj_extract(var_32, var_152, adj_32, adj_152, adj_168);
    wp::adj_extract(var_23, var_166, adj_23, adj_166, adj_167);
    wp::adj_add(var_119, var_165, adj_119, adj_165, adj_166);
    wp::adj_mul(var_160, var_163, adj_160, adj_163, adj_164);
    wp::adj_extract(var_26, var_162, adj_26, adj_162, adj_163);
    wp::adj_add(var_152, var_161, adj_152, adj_161, adj_162);
    wp::adj_extract(var_29, var_119, adj_29, adj_119, adj_160);
    // adj: grad = wp.vec2(gx[a] * wy[b + 1], wx[a + 1] * gy[b]) * grid.inv_dx                <L 311>
    wp::adj_mul(var_155, var_158, adj_155, adj_158, adj_159);
    wp::adj_extract(var_26, var_157, adj_26, adj_157, adj_158);
    wp::adj_add(var_152, var_156, adj_152, adj_156, adj_157);
    wp::adj_extract(var_23, var_154, adj_23, adj_154, adj_155);
    wp::adj_add(var_119, var_153, adj_119, adj_153, adj_154);
    // adj: w = wx[a + 1] * wy[b + 1]                                                         <L 310>
    wp::adj_atomic_add(var_grid_f, var_144, var_150, adj_grid_f, adj_144, adj_150, adj_151);
    wp::adj_add(var_147, var_149, adj_147, adj_149, adj_150);
    wp::adj_mul(var_148, var_17, adj_148, adj_17, adj_149);
    wp::adj_mul(var_127, var_49, adj_127, adj_49, adj_148);
    wp::adj_mul(var_145, var_146, adj_145, adj_146, adj_147);
    wp::adj_mul(var_47, var_140, adj_47, adj_140, adj_146);
    wp::adj_neg(var_52, adj_52, adj_145);
    adj_node_index_0(var_6, var_142, var_143, var_grid, adj_6, adj_142, adj_143, adj_grid, adj_144);
    wp::adj_add(var_38, var_120, adj_38, adj_120, adj_143);
    wp::adj_add(var_35, var_119, adj_35, adj_119, adj_142);
    // adj: wp.atomic_add(grid_f, node_index(s, bx + a, by + b, grid), -vol * (sig * grad) + w * mp * g)  <L 312>
    wp::adj_mul(var_138, var_141, adj_138, adj_139, adj_140);
    adj_grid.inv_dx += adj_139;
    wp::adj_vec_t(var_132, var_137, adj_132, adj_137, adj_138);
    wp::adj_mul(var_135, var_136, adj_135, adj_136, adj_137);
    wp::adj_extract(var_32, var_120, adj_32, adj_120, adj_136);
    wp::adj_extract(var_23, var_134, adj_23, adj_134, adj_135);
    wp::adj_add(var_119, var_133, adj_119, adj_133, adj_134);
    wp::adj_mul(var_128, var_131, adj_128, adj_131, adj_132);
    wp::adj_extract(var_26, var_130, adj_26, adj_130, adj_131);
    wp::adj_add(var_120, var_129, adj_120, adj_129, adj_130);
    wp::adj_extract(var_29, var_119, adj_29, adj_119, adj_128);
    // adj: grad = wp.vec2(gx[a] * wy[b + 1], wx[a + 1] * gy[b]) * grid.inv_dx                <L 311>
    wp::adj_mul(var_123, var_126, adj_123, adj_126, adj_127);
    wp::adj_extract(var_26, var_125, adj_26, adj_125, adj_126);
    wp::adj_add(var_120, var_124, adj_120, adj_124, adj_125);
    wp::adj_extract(var_23, var_122, adj_23, adj_122, adj_123);
    wp::adj_add(var_119, var_121, adj_119, adj_121, adj_122);
    // adj: w = wx[a + 1] * wy[b + 1]                                                         <L 310>
    // adj: for b in range(SUPPORT):                                                          <L 309>
    wp::adj_atomic_add(var_grid_f, var_111, var_117, adj_grid_f, adj_111, adj_117, adj_118);
    wp::adj_add(var_114, var_116, adj_114, adj_116, adj_117);
    wp::adj_mul(var_115, var_17, adj_115, adj_17, adj_116);
    wp::adj_mul(var_94, var_49, adj_94, adj_49, adj_115);
    wp::adj_mul(var_112, var_113, adj_112, adj_113, adj_114);
    wp::adj_mul(var_47, var_107, adj_47, adj_107, adj_113);
    wp::adj_neg(var_52, adj_52, adj_112);
    adj_node_index_0(var_6, var_109, var_110, var_grid, adj_6, adj_109, adj_110, adj_grid, adj_111);
    wp::adj_add(var_38, var_87, adj_38, adj_87, adj_110);
    wp::adj_add(var_35, var_54, adj_35, adj_54, adj_109);
    // adj: wp.atomic_add(grid_f, node_index(s, bx + a, by + b, grid), -vol * (sig * grad) + w * mp * g)  <L 312>
    wp::adj_mul(var_105, var_108, adj_105, adj_106, adj_107);
    adj_grid.inv_dx += adj_106;
    wp::adj_vec_t(var_99, var_104, adj_99, adj_104, adj_105);
    wp::adj_mul(var_102, var_103, adj_102, adj_103, adj_104);
    wp::adj_extract(var_32, var_87, adj_32, adj_87, adj_103);
    wp::adj_extract(var_23, var_101, adj_23, adj_101, adj_102);
    wp::adj_add(var_54, var_100, adj_54, adj_100, adj_101);
    wp::adj_mul(var_95, var_98, adj_95, adj_98, adj_99);
    wp::adj_extract(var_26, var_97, adj_26, adj_97, adj_98);
    wp::adj_add(var_87, var_96, adj_87, adj_96, adj_97);
    wp::adj_extract(var_29, var_54, adj_29, adj_54, adj_95);
    // adj: grad = wp.vec2(gx[a] * wy[b + 1], wx[a + 1] * gy[b]) * grid.inv_dx                <L 311>
    wp::adj_mul(var_90, var_93, adj_90, adj_93, adj_94);
    wp::adj_extract(var_26, var_92, adj_26, adj_92, adj_93);
    wp::adj_add(var_87, var_91, adj_87, adj_91, adj_92);
    wp::adj_extract(var_23, var_89, adj_23, adj_89, adj_90);
    wp::adj_add(var_54, var_88, adj_54, adj_88, adj_89);
    // adj: w = wx[a + 1] * wy[b + 1]                                                         <L 310>
    wp::adj_atomic_add(var_grid_f, var_79, var_85, adj_grid_f, adj_79, adj_85, adj_86);
    wp::adj_add(var_82, var_84, adj_82, adj_84, adj_85);
    wp::adj_mul(var_83, var_17, adj_83, adj_17, adj_84);
    wp::adj_mul(var_62, var_49, adj_62, adj_49, adj_83);
    wp::adj_mul(var_80, var_81, adj_80, adj_81, adj_82);
    wp::adj_mul(var_47, var_75, adj_47, adj_75, adj_81);
    wp::adj_neg(var_52, adj_52, adj_80);
    adj_node_index_0(var_6, var_77, var_78, var_grid, adj_6, adj_77, adj_78, adj_grid, adj_79);
    wp::adj_add(var_38, var_55, adj_38, adj_55, adj_78);
    wp::adj_add(var_35, var_54, adj_35, adj_54, adj_77);
    // adj: wp.atomic_add(grid_f, node_index(s, bx + a, by + b, grid), -vol * (sig * grad) + w * mp * g)  <L 312>
    wp::adj_mul(var_73, var_76, adj_73, adj_74, adj_75);
    adj_grid.inv_dx += adj_74;
    wp::adj_vec_t(var_67, var_72, adj_67, adj_72, adj_73);
    wp::adj_mul(var_70, var_71, adj_70, adj_71, adj_72);
    wp::adj_extract(var_32, var_55, adj_32, adj_55, adj_71);
    wp::adj_extract(var_23, var_69, adj_23, adj_69, adj_70);
    wp::adj_add(var_54, var_68, adj_54, adj_68, adj_69);
    wp::adj_mul(var_63, var_66, adj_63, adj_66, adj_67);
    wp::adj_extract(var_26, var_65, adj_26, adj_65, adj_66);
    wp::adj_add(var_55, var_64, adj_55, adj_64, adj_65);
    wp::adj_extract(var_29, var_54, adj_29, adj_54, adj_63);
    // adj: grad = wp.vec2(gx[a] * wy[b + 1], wx[a + 1] * gy[b]) * grid.inv_dx                <L 311>
    wp::adj_mul(var_58, var_61, adj_58, adj_61, adj_62);
    wp::adj_extract(var_26, var_60, adj_26, adj_60, adj_61);
    wp::adj_add(var_55, var_59, adj_55, adj_59, adj_60);
    wp::adj_extract(var_23, var_57, adj_23, adj_57, adj_58);
    wp::adj_add(var_54, var_56, adj_54, adj_56, adj_57);
    // adj: w = wx[a + 1] * wy[b + 1]                                                         <L 310>
    // adj: for b in range(SUPPORT):                                                          <L 309>
    // adj: for a in range(SUPPORT):                                                          <L 308>
    wp::adj_copy(var_53, adj_51, adj_52);
    wp::adj_address(var_volume, var_0, adj_volume, adj_0, adj_51);
    // adj: vol = volume[p]                                                                   <L 307>
    wp::adj_copy(var_50, adj_48, adj_49);
    wp::adj_address(var_mass, var_0, adj_mass, adj_0, adj_48);
    // adj: mp = mass[p]                                                                      <L 306>
    wp::adj_mat_t(var_40, var_42, var_44, var_46, adj_40, adj_42, adj_44, adj_46, adj_47);
    wp::adj_extract(var_15, var_45, adj_15, adj_45, adj_46);
    wp::adj_extract(var_15, var_43, adj_15, adj_43, adj_44);
    wp::adj_extract(var_15, var_41, adj_15, adj_41, adj_42);
    wp::adj_extract(var_15, var_39, adj_15, adj_39, adj_40);
    // adj: sig = wp.mat22(new_sig[0], new_sig[2], new_sig[2], new_sig[1])                    <L 305>
    wp::adj_extract(var_26, var_36, adj_26, adj_36, adj_37);
    // adj: by = int(wy[0])                                                                   <L 304>
    wp::adj_extract(var_23, var_33, adj_23, adj_33, adj_34);
    // adj: bx = int(wx[0])                                                                   <L 303>
    adj_shape_grads_0(var_31, var_22, adj_31, adj_22, adj_32);
    wp::adj_extract(var_19, var_30, adj_19, adj_30, adj_31);
    // adj: gy = shape_grads(fx[1], SHAPE)                                                    <L 302>
    adj_shape_grads_0(var_28, var_22, adj_28, adj_22, adj_29);
    wp::adj_extract(var_19, var_27, adj_19, adj_27, adj_28);
    // adj: gx = shape_grads(fx[0], SHAPE)                                                    <L 301>
    adj_shape_weights_0(var_25, var_22, adj_25, adj_22, adj_26);
    wp::adj_extract(var_19, var_24, adj_19, adj_24, adj_25);
    // adj: wy = shape_weights(fx[1], SHAPE)                                                  <L 300>
    adj_shape_weights_0(var_21, var_22, adj_21, adj_22, adj_23);
    wp::adj_extract(var_19, var_20, adj_19, adj_20, adj_21);
    // adj: wx = shape_weights(fx[0], SHAPE)                                                  <L 299>
    adj_grid_coord_0(var_9, var_grid, adj_9, adj_grid, adj_19);
    // adj: fx = grid_coord(xp, grid)                                                         <L 298>
    wp::adj_mul(var_18, var_gravity_scale, adj_16, adj_gravity_scale, adj_17);
    adj_12.gravity += adj_16;
    // adj: g = sp.gravity * gravity_scale                                                    <L 297>
    adj_particle_kernels__locals__constitutive_update_0(var_0, var_14, var_dt, var_12, var_stress, var_volume, adj_0, adj_14, adj_dt, adj_12, adj_stress, adj_volume, adj_15);
    adj_particle_kernels__locals__velocity_gradient_0(var_0, var_6, var_9, var_grid, var_grid_v, adj_0, adj_6, adj_9, adj_grid, adj_grid_v, adj_14);
    // adj: new_sig = constitutive_update(p, velocity_gradient(p, s, xp, grid, grid_v), dt, sp, stress, volume)  <L 296>
    wp::adj_copy(var_13, adj_11, adj_12);
    wp::adj_address(var_scenes, var_6, adj_scenes, adj_6, adj_11);
    // adj: sp = scenes[s]                                                                    <L 295>
    wp::adj_copy(var_10, adj_8, adj_9);
    wp::adj_address(var_x, var_0, adj_x, adj_0, adj_8);
    // adj: xp = x[p]                                                                         <L 294>
    wp::adj_copy(var_7, adj_5, adj_6);
    wp::adj_address(var_scene_of, var_0, adj_scene_of, adj_0, adj_5);
    // adj: s = scene_of[p]                                                                   <L 293>
    if (var_4) {
        label0:;
        // adj: return                                                                        <L 292>
    }
    adj_within_grid_0(var_3, var_grid, adj_1, adj_grid, adj_2);
    wp::adj_address(var_x, var_0, adj_x, adj_0, adj_1);
    // adj: if not within_grid(x[p], grid):                                                   <L 291>
    // adj: p = wp.tid()                                                                      <L 290>
    // adj: def stress_and_force(                                                             <L 273>
    return;
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void particle_kernels__locals__stress_and_force_3062ac63_cpu_forward_tasks(
    wp::launch_bounds_t<1> *dim,
    wp_args_particle_kernels__locals__stress_and_force_3062ac63 *_wp_args)
{
    for (size_t task_index = 0; task_index < dim->size; ++task_index)
    {
        particle_kernels__locals__stress_and_force_3062ac63_cpu_kernel_forward<wp_linear_contiguous>(*dim, task_index, _wp_args);
    }
}

static WP_FORCEINLINE void particle_kernels__locals__stress_and_force_3062ac63_cpu_forward_dispatch(
    wp::launch_bounds_t<1> *dim,
    wp_args_particle_kernels__locals__stress_and_force_3062ac63 *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    const bool wp_linear_contiguous = dim->coord_mult == 1 && ((_wp_args->scenes.strides[0] == (int)sizeof(SceneParams_cc0d9e86)) & (_wp_args->scene_of.strides[0] == (int)sizeof(wp::int32)) & (_wp_args->grid_v.strides[0] == (int)sizeof(wp::vec_t<2, wp::float32>)) & (_wp_args->x.strides[0] == (int)sizeof(wp::vec_t<2, wp::float32>)) & (_wp_args->stress.strides[0] == (int)sizeof(wp::vec_t<4, wp::float32>)) & (_wp_args->volume.strides[0] == (int)sizeof(wp::float32)) & (_wp_args->mass.strides[0] == (int)sizeof(wp::float32)) & (_wp_args->grid_f.strides[0] == (int)sizeof(wp::vec_t<2, wp::float32>)));
    if (wp_linear_contiguous)
        particle_kernels__locals__stress_and_force_3062ac63_cpu_forward_tasks<true>(dim, _wp_args);
    else
        particle_kernels__locals__stress_and_force_3062ac63_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void particle_kernels__locals__stress_and_force_3062ac63_cpu_forward(
    wp::launch_bounds_t<1> *dim,
    wp_args_particle_kernels__locals__stress_and_force_3062ac63 *_wp_args)
{
    particle_kernels__locals__stress_and_force_3062ac63_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void particle_kernels__locals__stress_and_force_3062ac63_cpu_backward_tasks(
    wp::launch_bounds_t<1> *dim,
    wp_args_particle_kernels__locals__stress_and_force_3062ac63 *_wp_args,
    wp_args_particle_kernels__locals__stress_and_force_3062ac63 *_wp_adj_args)
{
    for (size_t task_index = 0; task_index < dim->size; ++task_index)
    {
        particle_kernels__locals__stress_and_force_3062ac63_cpu_kernel_backward<wp_linear_contiguous>(
            *dim, task_index, _wp_args, _wp_adj_args);
    }
}

static WP_FORCEINLINE void particle_kernels__locals__stress_and_force_3062ac63_cpu_backward_dispatch(
    wp::launch_bounds_t<1> *dim,
    wp_args_particle_kernels__locals__stress_and_force_3062ac63 *_wp_args,
    wp_args_particle_kernels__locals__stress_and_force_3062ac63 *_wp_adj_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    const bool wp_linear_contiguous = dim->coord_mult == 1 && ((_wp_args->scenes.strides[0] == (int)sizeof(SceneParams_cc0d9e86)) & (_wp_adj_args->scenes.strides[0] == (int)sizeof(SceneParams_cc0d9e86)) & (_wp_args->scene_of.strides[0] == (int)sizeof(wp::int32)) & (_wp_adj_args->scene_of.strides[0] == (int)sizeof(wp::int32)) & (_wp_args->grid_v.strides[0] == (int)sizeof(wp::vec_t<2, wp::float32>)) & (_wp_adj_args->grid_v.strides[0] == (int)sizeof(wp::vec_t<2, wp::float32>)) & (_wp_args->x.strides[0] == (int)sizeof(wp::vec_t<2, wp::float32>)) & (_wp_adj_args->x.strides[0] == (int)sizeof(wp::vec_t<2, wp::float32>)) & (_wp_args->stress.strides[0] == (int)sizeof(wp::vec_t<4, wp::float32>)) & (_wp_adj_args->stress.strides[0] == (int)sizeof(wp::vec_t<4, wp::float32>)) & (_wp_args->volume.strides[0] == (int)sizeof(wp::float32)) & (_wp_adj_args->volume.strides[0] == (int)sizeof(wp::float32)) & (_wp_args->mass.strides[0] == (int)sizeof(wp::float32)) & (_wp_adj_args->mass.strides[0] == (int)sizeof(wp::float32)) & (_wp_args->grid_f.strides[0] == (int)sizeof(wp::vec_t<2, wp::float32>)) & (_wp_adj_args->grid_f.strides[0] == (int)sizeof(wp::vec_t<2, wp::float32>)));
    if (wp_linear_contiguous)
        particle_kernels__locals__stress_and_force_3062ac63_cpu_backward_tasks<true>(dim, _wp_args, _wp_adj_args);
    else
        particle_kernels__locals__stress_and_force_3062ac63_cpu_backward_tasks<false>(dim, _wp_args, _wp_adj_args);
}

extern "C" {

WP_API void particle_kernels__locals__stress_and_force_3062ac63_cpu_backward(
    wp::launch_bounds_t<1> *dim,
    wp_args_particle_kernels__locals__stress_and_force_3062ac63 *_wp_args,
    wp_args_particle_kernels__locals__stress_and_force_3062ac63 *_wp_adj_args)
{
    particle_kernels__locals__stress_and_force_3062ac63_cpu_backward_dispatch(dim, _wp_args, _wp_adj_args);
}

} // extern C

struct wp_args_particle_kernels__locals__p2g_e6f74b0e {
    GridSpec_2badfcc9 grid;
    wp::array_t<SceneParams_cc0d9e86> scenes;
    wp::array_t<wp::int32> scene_of;
    wp::array_t<wp::vec_t<2, wp::float32>> x;
    wp::array_t<wp::vec_t<2, wp::float32>> v;
    wp::array_t<wp::mat_t<2, 2, wp::float32>> affine;
    wp::array_t<wp::vec_t<4, wp::float32>> stress;
    wp::array_t<wp::float32> volume;
    wp::array_t<wp::float32> mass;
    wp::float32 gravity_scale;
    wp::int32 with_force;
    wp::array_t<wp::float32> grid_m;
    wp::array_t<wp::vec_t<2, wp::float32>> grid_mv;
    wp::array_t<wp::vec_t<2, wp::float32>> grid_f;
};


template <bool wp_linear_contiguous>
static void particle_kernels__locals__p2g_e6f74b0e_cpu_kernel_forward(
    wp::launch_bounds_t<1> dim,
    size_t task_index,
    wp_args_particle_kernels__locals__p2g_e6f74b0e *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;
    wp_args_particle_kernels__locals__p2g_e6f74b0e wp_contiguous_args;
    if constexpr (wp_linear_contiguous)
    {
        wp_contiguous_args = *_wp_args;
        wp_contiguous_args.scenes.strides[0] = sizeof(SceneParams_cc0d9e86);
        wp_contiguous_args.scene_of.strides[0] = sizeof(wp::int32);
        wp_contiguous_args.x.strides[0] = sizeof(wp::vec_t<2, wp::float32>);
        wp_contiguous_args.v.strides[0] = sizeof(wp::vec_t<2, wp::float32>);
        wp_contiguous_args.affine.strides[0] = sizeof(wp::mat_t<2, 2, wp::float32>);
        wp_contiguous_args.stress.strides[0] = sizeof(wp::vec_t<4, wp::float32>);
        wp_contiguous_args.volume.strides[0] = sizeof(wp::float32);
        wp_contiguous_args.mass.strides[0] = sizeof(wp::float32);
        wp_contiguous_args.grid_m.strides[0] = sizeof(wp::float32);
        wp_contiguous_args.grid_mv.strides[0] = sizeof(wp::vec_t<2, wp::float32>);
        wp_contiguous_args.grid_f.strides[0] = sizeof(wp::vec_t<2, wp::float32>);
        _wp_args = &wp_contiguous_args;
    }
    //---------
    // argument vars
    GridSpec_2badfcc9 var_grid = _wp_args->grid;
    wp::array_t<SceneParams_cc0d9e86> var_scenes = _wp_args->scenes;
    wp::array_t<wp::int32> var_scene_of = _wp_args->scene_of;
    wp::array_t<wp::vec_t<2, wp::float32>> var_x = _wp_args->x;
    wp::array_t<wp::vec_t<2, wp::float32>> var_v = _wp_args->v;
    wp::array_t<wp::mat_t<2, 2, wp::float32>> var_affine = _wp_args->affine;
    wp::array_t<wp::vec_t<4, wp::float32>> var_stress = _wp_args->stress;
    wp::array_t<wp::float32> var_volume = _wp_args->volume;
    wp::array_t<wp::float32> var_mass = _wp_args->mass;
    wp::float32 var_gravity_scale = _wp_args->gravity_scale;
    wp::int32 var_with_force = _wp_args->with_force;
    wp::array_t<wp::float32> var_grid_m = _wp_args->grid_m;
    wp::array_t<wp::vec_t<2, wp::float32>> var_grid_mv = _wp_args->grid_mv;
    wp::array_t<wp::vec_t<2, wp::float32>> var_grid_f = _wp_args->grid_f;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::vec_t<2, wp::float32>* var_1;
    bool var_2;
    wp::vec_t<2, wp::float32> var_3;
    bool var_4;
    wp::int32* var_5;
    wp::int32 var_6;
    wp::int32 var_7;
    SceneParams_cc0d9e86* var_8;
    wp::vec_t<2, wp::float32>* var_9;
    wp::vec_t<2, wp::float32> var_10;
    wp::vec_t<2, wp::float32> var_11;
    wp::vec_t<2, wp::float32>* var_12;
    wp::vec_t<2, wp::float32> var_13;
    wp::vec_t<2, wp::float32> var_14;
    const wp::int32 var_15 = 0;
    wp::float32 var_16;
    const wp::int32 var_17 = 0;
    wp::vec_t<4, wp::float32> var_18;
    const wp::int32 var_19 = 1;
    wp::float32 var_20;
    wp::vec_t<4, wp::float32> var_21;
    const wp::int32 var_22 = 0;
    wp::float32 var_23;
    wp::vec_t<3, wp::float32> var_24;
    const wp::int32 var_25 = 1;
    wp::float32 var_26;
    wp::vec_t<3, wp::float32> var_27;
    const wp::int32 var_28 = 0;
    wp::float32 var_29;
    wp::int32 var_30;
    const wp::int32 var_31 = 0;
    wp::float32 var_32;
    wp::int32 var_33;
    wp::vec_t<4, wp::float32>* var_34;
    const wp::int32 var_35 = 0;
    wp::float32 var_36;
    wp::vec_t<4, wp::float32> var_37;
    wp::vec_t<4, wp::float32>* var_38;
    const wp::int32 var_39 = 2;
    wp::float32 var_40;
    wp::vec_t<4, wp::float32> var_41;
    wp::vec_t<4, wp::float32>* var_42;
    const wp::int32 var_43 = 2;
    wp::float32 var_44;
    wp::vec_t<4, wp::float32> var_45;
    wp::vec_t<4, wp::float32>* var_46;
    const wp::int32 var_47 = 1;
    wp::float32 var_48;
    wp::vec_t<4, wp::float32> var_49;
    wp::mat_t<2, 2, wp::float32> var_50;
    wp::float32* var_51;
    wp::float32 var_52;
    wp::float32 var_53;
    wp::float32* var_54;
    wp::float32 var_55;
    wp::float32 var_56;
    const wp::int32 var_57 = 0;
    const wp::int32 var_58 = 0;
    const wp::int32 var_59 = 1;
    wp::int32 var_60;
    wp::float32 var_61;
    const wp::int32 var_62 = 1;
    wp::int32 var_63;
    wp::float32 var_64;
    wp::float32 var_65;
    wp::float32 var_66;
    const wp::int32 var_67 = 1;
    wp::int32 var_68;
    wp::float32 var_69;
    wp::float32 var_70;
    const wp::int32 var_71 = 1;
    wp::int32 var_72;
    wp::float32 var_73;
    wp::float32 var_74;
    wp::float32 var_75;
    wp::vec_t<2, wp::float32> var_76;
    wp::float32* var_77;
    wp::vec_t<2, wp::float32> var_78;
    wp::float32 var_79;
    wp::int32 var_80;
    wp::int32* var_81;
    wp::int32 var_82;
    wp::int32 var_83;
    wp::float32 var_84;
    wp::int32 var_85;
    wp::int32* var_86;
    wp::int32 var_87;
    wp::int32 var_88;
    wp::float32 var_89;
    wp::vec_t<2, wp::float32> var_90;
    wp::float32* var_91;
    wp::vec_t<2, wp::float32> var_92;
    wp::float32 var_93;
    wp::int32 var_94;
    wp::int32 var_95;
    wp::int32 var_96;
    wp::float32 var_97;
    wp::float32 var_98;
    wp::float32 var_99;
    wp::vec_t<2, wp::float32>* var_100;
    wp::mat_t<2, 2, wp::float32>* var_101;
    wp::vec_t<2, wp::float32>* var_102;
    wp::vec_t<2, wp::float32> var_103;
    wp::vec_t<2, wp::float32> var_104;
    wp::vec_t<2, wp::float32> var_105;
    wp::mat_t<2, 2, wp::float32> var_106;
    wp::vec_t<2, wp::float32> var_107;
    wp::vec_t<2, wp::float32> var_108;
    wp::vec_t<2, wp::float32> var_109;
    wp::vec_t<2, wp::float32> var_110;
    const wp::int32 var_111 = 1;
    bool var_112;
    wp::float32 var_113;
    wp::vec_t<2, wp::float32> var_114;
    wp::vec_t<2, wp::float32> var_115;
    wp::float32 var_116;
    wp::vec_t<2, wp::float32> var_117;
    wp::vec_t<2, wp::float32> var_118;
    wp::vec_t<2, wp::float32> var_119;
    const wp::int32 var_120 = 1;
    const wp::int32 var_121 = 1;
    wp::int32 var_122;
    wp::float32 var_123;
    const wp::int32 var_124 = 1;
    wp::int32 var_125;
    wp::float32 var_126;
    wp::float32 var_127;
    wp::float32 var_128;
    const wp::int32 var_129 = 1;
    wp::int32 var_130;
    wp::float32 var_131;
    wp::float32 var_132;
    const wp::int32 var_133 = 1;
    wp::int32 var_134;
    wp::float32 var_135;
    wp::float32 var_136;
    wp::float32 var_137;
    wp::vec_t<2, wp::float32> var_138;
    wp::float32* var_139;
    wp::vec_t<2, wp::float32> var_140;
    wp::float32 var_141;
    wp::int32 var_142;
    wp::int32* var_143;
    wp::int32 var_144;
    wp::int32 var_145;
    wp::float32 var_146;
    wp::int32 var_147;
    wp::int32* var_148;
    wp::int32 var_149;
    wp::int32 var_150;
    wp::float32 var_151;
    wp::vec_t<2, wp::float32> var_152;
    wp::float32* var_153;
    wp::vec_t<2, wp::float32> var_154;
    wp::float32 var_155;
    wp::int32 var_156;
    wp::int32 var_157;
    wp::int32 var_158;
    wp::float32 var_159;
    wp::float32 var_160;
    wp::float32 var_161;
    wp::vec_t<2, wp::float32>* var_162;
    wp::mat_t<2, 2, wp::float32>* var_163;
    wp::vec_t<2, wp::float32>* var_164;
    wp::vec_t<2, wp::float32> var_165;
    wp::vec_t<2, wp::float32> var_166;
    wp::vec_t<2, wp::float32> var_167;
    wp::mat_t<2, 2, wp::float32> var_168;
    wp::vec_t<2, wp::float32> var_169;
    wp::vec_t<2, wp::float32> var_170;
    wp::vec_t<2, wp::float32> var_171;
    wp::vec_t<2, wp::float32> var_172;
    const wp::int32 var_173 = 1;
    bool var_174;
    wp::float32 var_175;
    wp::vec_t<2, wp::float32> var_176;
    wp::vec_t<2, wp::float32> var_177;
    wp::float32 var_178;
    wp::vec_t<2, wp::float32> var_179;
    wp::vec_t<2, wp::float32> var_180;
    wp::vec_t<2, wp::float32> var_181;
    const wp::int32 var_182 = 1;
    const wp::int32 var_183 = 0;
    const wp::int32 var_184 = 1;
    wp::int32 var_185;
    wp::float32 var_186;
    const wp::int32 var_187 = 1;
    wp::int32 var_188;
    wp::float32 var_189;
    wp::float32 var_190;
    wp::float32 var_191;
    const wp::int32 var_192 = 1;
    wp::int32 var_193;
    wp::float32 var_194;
    wp::float32 var_195;
    const wp::int32 var_196 = 1;
    wp::int32 var_197;
    wp::float32 var_198;
    wp::float32 var_199;
    wp::float32 var_200;
    wp::vec_t<2, wp::float32> var_201;
    wp::float32* var_202;
    wp::vec_t<2, wp::float32> var_203;
    wp::float32 var_204;
    wp::int32 var_205;
    wp::int32* var_206;
    wp::int32 var_207;
    wp::int32 var_208;
    wp::float32 var_209;
    wp::int32 var_210;
    wp::int32* var_211;
    wp::int32 var_212;
    wp::int32 var_213;
    wp::float32 var_214;
    wp::vec_t<2, wp::float32> var_215;
    wp::float32* var_216;
    wp::vec_t<2, wp::float32> var_217;
    wp::float32 var_218;
    wp::int32 var_219;
    wp::int32 var_220;
    wp::int32 var_221;
    wp::float32 var_222;
    wp::float32 var_223;
    wp::float32 var_224;
    wp::vec_t<2, wp::float32>* var_225;
    wp::mat_t<2, 2, wp::float32>* var_226;
    wp::vec_t<2, wp::float32>* var_227;
    wp::vec_t<2, wp::float32> var_228;
    wp::vec_t<2, wp::float32> var_229;
    wp::vec_t<2, wp::float32> var_230;
    wp::mat_t<2, 2, wp::float32> var_231;
    wp::vec_t<2, wp::float32> var_232;
    wp::vec_t<2, wp::float32> var_233;
    wp::vec_t<2, wp::float32> var_234;
    wp::vec_t<2, wp::float32> var_235;
    const wp::int32 var_236 = 1;
    bool var_237;
    wp::float32 var_238;
    wp::vec_t<2, wp::float32> var_239;
    wp::vec_t<2, wp::float32> var_240;
    wp::float32 var_241;
    wp::vec_t<2, wp::float32> var_242;
    wp::vec_t<2, wp::float32> var_243;
    wp::vec_t<2, wp::float32> var_244;
    const wp::int32 var_245 = 1;
    const wp::int32 var_246 = 1;
    wp::int32 var_247;
    wp::float32 var_248;
    const wp::int32 var_249 = 1;
    wp::int32 var_250;
    wp::float32 var_251;
    wp::float32 var_252;
    wp::float32 var_253;
    const wp::int32 var_254 = 1;
    wp::int32 var_255;
    wp::float32 var_256;
    wp::float32 var_257;
    const wp::int32 var_258 = 1;
    wp::int32 var_259;
    wp::float32 var_260;
    wp::float32 var_261;
    wp::float32 var_262;
    wp::vec_t<2, wp::float32> var_263;
    wp::float32* var_264;
    wp::vec_t<2, wp::float32> var_265;
    wp::float32 var_266;
    wp::int32 var_267;
    wp::int32* var_268;
    wp::int32 var_269;
    wp::int32 var_270;
    wp::float32 var_271;
    wp::int32 var_272;
    wp::int32* var_273;
    wp::int32 var_274;
    wp::int32 var_275;
    wp::float32 var_276;
    wp::vec_t<2, wp::float32> var_277;
    wp::float32* var_278;
    wp::vec_t<2, wp::float32> var_279;
    wp::float32 var_280;
    wp::int32 var_281;
    wp::int32 var_282;
    wp::int32 var_283;
    wp::float32 var_284;
    wp::float32 var_285;
    wp::float32 var_286;
    wp::vec_t<2, wp::float32>* var_287;
    wp::mat_t<2, 2, wp::float32>* var_288;
    wp::vec_t<2, wp::float32>* var_289;
    wp::vec_t<2, wp::float32> var_290;
    wp::vec_t<2, wp::float32> var_291;
    wp::vec_t<2, wp::float32> var_292;
    wp::mat_t<2, 2, wp::float32> var_293;
    wp::vec_t<2, wp::float32> var_294;
    wp::vec_t<2, wp::float32> var_295;
    wp::vec_t<2, wp::float32> var_296;
    wp::vec_t<2, wp::float32> var_297;
    const wp::int32 var_298 = 1;
    bool var_299;
    wp::float32 var_300;
    wp::vec_t<2, wp::float32> var_301;
    wp::vec_t<2, wp::float32> var_302;
    wp::float32 var_303;
    wp::vec_t<2, wp::float32> var_304;
    wp::vec_t<2, wp::float32> var_305;
    wp::vec_t<2, wp::float32> var_306;
    //---------
    // forward
    // def p2g(                                                                               <L 187>
    // p = wp.tid()                                                                           <L 204>
    var_0 = builtin_tid1d();
    // if not within_grid(x[p], grid):                                                        <L 205>
    var_1 = wp::address(var_x, var_0);
    var_3 = wp::load(var_1);
    var_2 = within_grid_0(var_3, var_grid);
    var_4 = wp::unot(var_2);
    if (var_4) {
        // return                                                                             <L 206>
        return;
    }
    // s = scene_of[p]                                                                        <L 207>
    var_5 = wp::address(var_scene_of, var_0);
    var_7 = wp::load(var_5);
    var_6 = wp::copy(var_7);
    // g = scenes[s].gravity * gravity_scale                                                  <L 208>
    var_8 = wp::address(var_scenes, var_6);
    var_9 = &(((*wp::address(var_scenes, var_6))).gravity);
    var_11 = wp::load(var_9);
    var_10 = wp::mul(var_11, var_gravity_scale);
    // fx = grid_coord(x[p], grid)                                                            <L 209>
    var_12 = wp::address(var_x, var_0);
    var_14 = wp::load(var_12);
    var_13 = grid_coord_0(var_14, var_grid);
    // wx = shape_weights(fx[0], SHAPE)                                                       <L 210>
    var_16 = wp::extract(var_13, var_15);
    var_18 = shape_weights_0(var_16, var_17);
    // wy = shape_weights(fx[1], SHAPE)                                                       <L 211>
    var_20 = wp::extract(var_13, var_19);
    var_21 = shape_weights_0(var_20, var_17);
    // gx = shape_grads(fx[0], SHAPE)                                                         <L 212>
    var_23 = wp::extract(var_13, var_22);
    var_24 = shape_grads_0(var_23, var_17);
    // gy = shape_grads(fx[1], SHAPE)                                                         <L 213>
    var_26 = wp::extract(var_13, var_25);
    var_27 = shape_grads_0(var_26, var_17);
    // bx = int(wx[0])                                                                        <L 214>
    var_29 = wp::extract(var_18, var_28);
    var_30 = wp::int(var_29);
    // by = int(wy[0])                                                                        <L 215>
    var_32 = wp::extract(var_21, var_31);
    var_33 = wp::int(var_32);
    // sig = wp.mat22(stress[p][0], stress[p][2], stress[p][2], stress[p][1])                 <L 216>
    var_34 = wp::address(var_stress, var_0);
    var_37 = wp::load(var_34);
    var_36 = wp::extract(var_37, var_35);
    var_38 = wp::address(var_stress, var_0);
    var_41 = wp::load(var_38);
    var_40 = wp::extract(var_41, var_39);
    var_42 = wp::address(var_stress, var_0);
    var_45 = wp::load(var_42);
    var_44 = wp::extract(var_45, var_43);
    var_46 = wp::address(var_stress, var_0);
    var_49 = wp::load(var_46);
    var_48 = wp::extract(var_49, var_47);
    var_50 = wp::mat_t<2, 2, wp::float32>(var_36, var_40, var_44, var_48);
    // mp = mass[p]                                                                           <L 217>
    var_51 = wp::address(var_mass, var_0);
    var_53 = wp::load(var_51);
    var_52 = wp::copy(var_53);
    // vol = volume[p]                                                                        <L 218>
    var_54 = wp::address(var_volume, var_0);
    var_56 = wp::load(var_54);
    var_55 = wp::copy(var_56);
    // for a in range(SUPPORT):                                                               <L 219>
    // for b in range(SUPPORT):                                                               <L 220>
    // w = wx[a + 1] * wy[b + 1]                                                              <L 221>
    var_60 = wp::add(var_57, var_59);
    var_61 = wp::extract(var_18, var_60);
    var_63 = wp::add(var_58, var_62);
    var_64 = wp::extract(var_21, var_63);
    var_65 = wp::mul(var_61, var_64);
    // grad = wp.vec2(gx[a] * wy[b + 1], wx[a + 1] * gy[b]) * grid.inv_dx                     <L 222>
    var_66 = wp::extract(var_24, var_57);
    var_68 = wp::add(var_58, var_67);
    var_69 = wp::extract(var_21, var_68);
    var_70 = wp::mul(var_66, var_69);
    var_72 = wp::add(var_57, var_71);
    var_73 = wp::extract(var_18, var_72);
    var_74 = wp::extract(var_27, var_58);
    var_75 = wp::mul(var_73, var_74);
    var_76 = wp::vec_t<2, wp::float32>(var_70, var_75);
    var_77 = &((var_grid).inv_dx);
    var_79 = wp::load(var_77);
    var_78 = wp::mul(var_76, var_79);
    // xi = wp.vec2(float(bx + a - grid.pad), float(by + b - grid.pad)) * grid.dx             <L 223>
    var_80 = wp::add(var_30, var_57);
    var_81 = &((var_grid).pad);
    var_83 = wp::load(var_81);
    var_82 = wp::sub(var_80, var_83);
    var_84 = wp::float(var_82);
    var_85 = wp::add(var_33, var_58);
    var_86 = &((var_grid).pad);
    var_88 = wp::load(var_86);
    var_87 = wp::sub(var_85, var_88);
    var_89 = wp::float(var_87);
    var_90 = wp::vec_t<2, wp::float32>(var_84, var_89);
    var_91 = &((var_grid).dx);
    var_93 = wp::load(var_91);
    var_92 = wp::mul(var_90, var_93);
    // idx = node_index(s, bx + a, by + b, grid)                                              <L 224>
    var_94 = wp::add(var_30, var_57);
    var_95 = wp::add(var_33, var_58);
    var_96 = node_index_0(var_6, var_94, var_95, var_grid);
    // wp.atomic_add(grid_m, idx, w * mp)                                                     <L 225>
    var_97 = wp::mul(var_65, var_52);
    var_98 = wp::atomic_add(var_grid_m, var_96, var_97);
    // wp.atomic_add(grid_mv, idx, w * mp * (v[p] + affine[p] * (xi - x[p])))                 <L 226>
    var_99 = wp::mul(var_65, var_52);
    var_100 = wp::address(var_v, var_0);
    var_101 = wp::address(var_affine, var_0);
    var_102 = wp::address(var_x, var_0);
    var_104 = wp::load(var_102);
    var_103 = wp::sub(var_92, var_104);
    var_106 = wp::load(var_101);
    var_105 = wp::mul(var_106, var_103);
    var_108 = wp::load(var_100);
    var_107 = wp::add(var_108, var_105);
    var_109 = wp::mul(var_99, var_107);
    var_110 = wp::atomic_add(var_grid_mv, var_96, var_109);
    // if with_force == 1:                                                                    <L 227>
    var_112 = (var_with_force == var_111);
    if (var_112) {
        // wp.atomic_add(grid_f, idx, -vol * (sig * grad) + w * mp * g)                       <L 228>
        var_113 = wp::neg(var_55);
        var_114 = wp::mul(var_50, var_78);
        var_115 = wp::mul(var_113, var_114);
        var_116 = wp::mul(var_65, var_52);
        var_117 = wp::mul(var_116, var_10);
        var_118 = wp::add(var_115, var_117);
        var_119 = wp::atomic_add(var_grid_f, var_96, var_118);
    }
    // w = wx[a + 1] * wy[b + 1]                                                              <L 221>
    var_122 = wp::add(var_57, var_121);
    var_123 = wp::extract(var_18, var_122);
    var_125 = wp::add(var_120, var_124);
    var_126 = wp::extract(var_21, var_125);
    var_127 = wp::mul(var_123, var_126);
    // grad = wp.vec2(gx[a] * wy[b + 1], wx[a + 1] * gy[b]) * grid.inv_dx                     <L 222>
    var_128 = wp::extract(var_24, var_57);
    var_130 = wp::add(var_120, var_129);
    var_131 = wp::extract(var_21, var_130);
    var_132 = wp::mul(var_128, var_131);
    var_134 = wp::add(var_57, var_133);
    var_135 = wp::extract(var_18, var_134);
    var_136 = wp::extract(var_27, var_120);
    var_137 = wp::mul(var_135, var_136);
    var_138 = wp::vec_t<2, wp::float32>(var_132, var_137);
    var_139 = &((var_grid).inv_dx);
    var_141 = wp::load(var_139);
    var_140 = wp::mul(var_138, var_141);
    // xi = wp.vec2(float(bx + a - grid.pad), float(by + b - grid.pad)) * grid.dx             <L 223>
    var_142 = wp::add(var_30, var_57);
    var_143 = &((var_grid).pad);
    var_145 = wp::load(var_143);
    var_144 = wp::sub(var_142, var_145);
    var_146 = wp::float(var_144);
    var_147 = wp::add(var_33, var_120);
    var_148 = &((var_grid).pad);
    var_150 = wp::load(var_148);
    var_149 = wp::sub(var_147, var_150);
    var_151 = wp::float(var_149);
    var_152 = wp::vec_t<2, wp::float32>(var_146, var_151);
    var_153 = &((var_grid).dx);
    var_155 = wp::load(var_153);
    var_154 = wp::mul(var_152, var_155);
    // idx = node_index(s, bx + a, by + b, grid)                                              <L 224>
    var_156 = wp::add(var_30, var_57);
    var_157 = wp::add(var_33, var_120);
    var_158 = node_index_0(var_6, var_156, var_157, var_grid);
    // wp.atomic_add(grid_m, idx, w * mp)                                                     <L 225>
    var_159 = wp::mul(var_127, var_52);
    var_160 = wp::atomic_add(var_grid_m, var_158, var_159);
    // wp.atomic_add(grid_mv, idx, w * mp * (v[p] + affine[p] * (xi - x[p])))                 <L 226>
    var_161 = wp::mul(var_127, var_52);
    var_162 = wp::address(var_v, var_0);
    var_163 = wp::address(var_affine, var_0);
    var_164 = wp::address(var_x, var_0);
    var_166 = wp::load(var_164);
    var_165 = wp::sub(var_154, var_166);
    var_168 = wp::load(var_163);
    var_167 = wp::mul(var_168, var_165);
    var_170 = wp::load(var_162);
    var_169 = wp::add(var_170, var_167);
    var_171 = wp::mul(var_161, var_169);
    var_172 = wp::atomic_add(var_grid_mv, var_158, var_171);
    // if with_force == 1:                                                                    <L 227>
    var_174 = (var_with_force == var_173);
    if (var_174) {
        // wp.atomic_add(grid_f, idx, -vol * (sig * grad) + w * mp * g)                       <L 228>
        var_175 = wp::neg(var_55);
        var_176 = wp::mul(var_50, var_140);
        var_177 = wp::mul(var_175, var_176);
        var_178 = wp::mul(var_127, var_52);
        var_179 = wp::mul(var_178, var_10);
        var_180 = wp::add(var_177, var_179);
        var_181 = wp::atomic_add(var_grid_f, var_158, var_180);
    }
    // for b in range(SUPPORT):                                                               <L 220>
    // w = wx[a + 1] * wy[b + 1]                                                              <L 221>
    var_185 = wp::add(var_182, var_184);
    var_186 = wp::extract(var_18, var_185);
    var_188 = wp::add(var_183, var_187);
    var_189 = wp::extract(var_21, var_188);
    var_190 = wp::mul(var_186, var_189);
    // grad = wp.vec2(gx[a] * wy[b + 1], wx[a + 1] * gy[b]) * grid.inv_dx                     <L 222>
    var_191 = wp::extract(var_24, var_182);
    var_193 = wp::add(var_183, var_192);
    var_194 = wp::extract(var_21, var_193);
    var_195 = wp::mul(var_191, var_194);
    var_197 = wp::add(var_182, var_196);
    var_198 = wp::extract(var_18, var_197);
    var_199 = wp::extract(var_27, var_183);
    var_200 = wp::mul(var_198, var_199);
    var_201 = wp::vec_t<2, wp::float32>(var_195, var_200);
    var_202 = &((var_grid).inv_dx);
    var_204 = wp::load(var_202);
    var_203 = wp::mul(var_201, var_204);
    // xi = wp.vec2(float(bx + a - grid.pad), float(by + b - grid.pad)) * grid.dx             <L 223>
    var_205 = wp::add(var_30, var_182);
    var_206 = &((var_grid).pad);
    var_208 = wp::load(var_206);
    var_207 = wp::sub(var_205, var_208);
    var_209 = wp::float(var_207);
    var_210 = wp::add(var_33, var_183);
    var_211 = &((var_grid).pad);
    var_213 = wp::load(var_211);
    var_212 = wp::sub(var_210, var_213);
    var_214 = wp::float(var_212);
    var_215 = wp::vec_t<2, wp::float32>(var_209, var_214);
    var_216 = &((var_grid).dx);
    var_218 = wp::load(var_216);
    var_217 = wp::mul(var_215, var_218);
    // idx = node_index(s, bx + a, by + b, grid)                                              <L 224>
    var_219 = wp::add(var_30, var_182);
    var_220 = wp::add(var_33, var_183);
    var_221 = node_index_0(var_6, var_219, var_220, var_grid);
    // wp.atomic_add(grid_m, idx, w * mp)                                                     <L 225>
    var_222 = wp::mul(var_190, var_52);
    var_223 = wp::atomic_add(var_grid_m, var_221, var_222);
    // wp.atomic_add(grid_mv, idx, w * mp * (v[p] + affine[p] * (xi - x[p])))                 <L 226>
    var_224 = wp::mul(var_190, var_52);
    var_225 = wp::address(var_v, var_0);
    var_226 = wp::address(var_affine, var_0);
    var_227 = wp::address(var_x, var_0);
    var_229 = wp::load(var_227);
    var_228 = wp::sub(var_217, var_229);
    var_231 = wp::load(var_226);
    var_230 = wp::mul(var_231, var_228);
    var_233 = wp::load(var_225);
    var_232 = wp::add(var_233, var_230);
    var_234 = wp::mul(var_224, var_232);
    var_235 = wp::atomic_add(var_grid_mv, var_221, var_234);
    // if with_force == 1:                                                                    <L 227>
    var_237 = (var_with_force == var_236);
    if (var_237) {
        // wp.atomic_add(grid_f, idx, -vol * (sig * grad) + w * mp * g)                       <L 228>
        var_238 = wp::neg(var_55);
        var_239 = wp::mul(var_50, var_203);
        var_240 = wp::mul(var_238, var_239);
        var_241 = wp::mul(var_190, var_52);
        var_242 = wp::mul(var_241, var_10);
        var_243 = wp::add(var_240, var_242);
        var_244 = wp::atomic_add(var_grid_f, var_221, var_243);
    }
    // w = wx[a + 1] * wy[b + 1]                                                              <L 221>
    var_247 = wp::add(var_182, var_246);
    var_248 = wp::extract(var_18, var_247);
    var_250 = wp::add(var_245, var_249);
    var_251 = wp::extract(var_21, var_250);
    var_252 = wp::mul(var_248, var_251);
    // grad = wp.vec2(gx[a] * wy[b + 1], wx[a + 1] * gy[b]) * grid.inv_dx                     <L 222>
    var_253 = wp::extract(var_24, var_182);
    var_255 = wp::add(var_245, var_254);
    var_256 = wp::extract(var_21, var_255);
    var_257 = wp::mul(var_253, var_256);
    var_259 = wp::add(var_182, var_258);
    var_260 = wp::extract(var_18, var_259);
    var_261 = wp::extract(var_27, var_245);
    var_262 = wp::mul(var_260, var_261);
    var_263 = wp::vec_t<2, wp::float32>(var_257, var_262);
    var_264 = &((var_grid).inv_dx);
    var_266 = wp::load(var_264);
    var_265 = wp::mul(var_263, var_266);
    // xi = wp.vec2(float(bx + a - grid.pad), float(by + b - grid.pad)) * grid.dx             <L 223>
    var_267 = wp::add(var_30, var_182);
    var_268 = &((var_grid).pad);
    var_270 = wp::load(var_268);
    var_269 = wp::sub(var_267, var_270);
    var_271 = wp::float(var_269);
    var_272 = wp::add(var_33, var_245);
    var_273 = &((var_grid).pad);
    var_275 = wp::load(var_273);
    var_274 = wp::sub(var_272, var_275);
    var_276 = wp::float(var_274);
    var_277 = wp::vec_t<2, wp::float32>(var_271, var_276);
    var_278 = &((var_grid).dx);
    var_280 = wp::load(var_278);
    var_279 = wp::mul(var_277, var_280);
    // idx = node_index(s, bx + a, by + b, grid)                                              <L 224>
    var_281 = wp::add(var_30, var_182);
    var_282 = wp::add(var_33, var_245);
    var_283 = node_index_0(var_6, var_281, var_282, var_grid);
    // wp.atomic_add(grid_m, idx, w * mp)                                                     <L 225>
    var_284 = wp::mul(var_252, var_52);
    var_285 = wp::atomic_add(var_grid_m, var_283, var_284);
    // wp.atomic_add(grid_mv, idx, w * mp * (v[p] + affine[p] * (xi - x[p])))                 <L 226>
    var_286 = wp::mul(var_252, var_52);
    var_287 = wp::address(var_v, var_0);
    var_288 = wp::address(var_affine, var_0);
    var_289 = wp::address(var_x, var_0);
    var_291 = wp::load(var_289);
    var_290 = wp::sub(var_279, var_291);
    var_293 = wp::load(var_288);
    var_292 = wp::mul(var_293, var_290);
    var_295 = wp::load(var_287);
    var_294 = wp::add(var_295, var_292);
    var_296 = wp::mul(var_286, var_294);
    var_297 = wp::atomic_add(var_grid_mv, var_283, var_296);
    // if with_force == 1:                                                                    <L 227>
    var_299 = (var_with_force == var_298);
    if (var_299) {
        // wp.atomic_add(grid_f, idx, -vol * (sig * grad) + w * mp * g)                       <L 228>
        var_300 = wp::neg(var_55);
        var_301 = wp::mul(var_50, var_265);
        var_302 = wp::mul(var_300, var_301);
        var_303 = wp::mul(var_252, var_52);
        var_304 = wp::mul(var_303, var_10);
        var_305 = wp::add(var_302, var_304);
        var_306 = wp::atomic_add(var_grid_f, var_283, var_305);
    }
}



template <bool wp_linear_contiguous>
static void particle_kernels__locals__p2g_e6f74b0e_cpu_kernel_backward(
    wp::launch_bounds_t<1> dim,
    size_t task_index,
    wp_args_particle_kernels__locals__p2g_e6f74b0e *_wp_args,
    wp_args_particle_kernels__locals__p2g_e6f74b0e *_wp_adj_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;
    wp_args_particle_kernels__locals__p2g_e6f74b0e wp_contiguous_args;
    wp_args_particle_kernels__locals__p2g_e6f74b0e wp_contiguous_adj_args;
    if constexpr (wp_linear_contiguous)
    {
        wp_contiguous_args = *_wp_args;
        wp_contiguous_adj_args = *_wp_adj_args;
        wp_contiguous_args.scenes.strides[0] = sizeof(SceneParams_cc0d9e86);
        wp_contiguous_adj_args.scenes.strides[0] = sizeof(SceneParams_cc0d9e86);
        wp_contiguous_args.scene_of.strides[0] = sizeof(wp::int32);
        wp_contiguous_adj_args.scene_of.strides[0] = sizeof(wp::int32);
        wp_contiguous_args.x.strides[0] = sizeof(wp::vec_t<2, wp::float32>);
        wp_contiguous_adj_args.x.strides[0] = sizeof(wp::vec_t<2, wp::float32>);
        wp_contiguous_args.v.strides[0] = sizeof(wp::vec_t<2, wp::float32>);
        wp_contiguous_adj_args.v.strides[0] = sizeof(wp::vec_t<2, wp::float32>);
        wp_contiguous_args.affine.strides[0] = sizeof(wp::mat_t<2, 2, wp::float32>);
        wp_contiguous_adj_args.affine.strides[0] = sizeof(wp::mat_t<2, 2, wp::float32>);
        wp_contiguous_args.stress.strides[0] = sizeof(wp::vec_t<4, wp::float32>);
        wp_contiguous_adj_args.stress.strides[0] = sizeof(wp::vec_t<4, wp::float32>);
        wp_contiguous_args.volume.strides[0] = sizeof(wp::float32);
        wp_contiguous_adj_args.volume.strides[0] = sizeof(wp::float32);
        wp_contiguous_args.mass.strides[0] = sizeof(wp::float32);
        wp_contiguous_adj_args.mass.strides[0] = sizeof(wp::float32);
        wp_contiguous_args.grid_m.strides[0] = sizeof(wp::float32);
        wp_contiguous_adj_args.grid_m.strides[0] = sizeof(wp::float32);
        wp_contiguous_args.grid_mv.strides[0] = sizeof(wp::vec_t<2, wp::float32>);
        wp_contiguous_adj_args.grid_mv.strides[0] = sizeof(wp::vec_t<2, wp::float32>);
        wp_contiguous_args.grid_f.strides[0] = sizeof(wp::vec_t<2, wp::float32>);
        wp_contiguous_adj_args.grid_f.strides[0] = sizeof(wp::vec_t<2, wp::float32>);
        _wp_args = &wp_contiguous_args;
        _wp_adj_args = &wp_contiguous_adj_args;
    }
    //---------
    // argument vars
    GridSpec_2badfcc9 var_grid = _wp_args->grid;
    wp::array_t<SceneParams_cc0d9e86> var_scenes = _wp_args->scenes;
    wp::array_t<wp::int32> var_scene_of = _wp_args->scene_of;
    wp::array_t<wp::vec_t<2, wp::float32>> var_x = _wp_args->x;
    wp::array_t<wp::vec_t<2, wp::float32>> var_v = _wp_args->v;
    wp::array_t<wp::mat_t<2, 2, wp::float32>> var_affine = _wp_args->affine;
    wp::array_t<wp::vec_t<4, wp::float32>> var_stress = _wp_args->stress;
    wp::array_t<wp::float32> var_volume = _wp_args->volume;
    wp::array_t<wp::float32> var_mass = _wp_args->mass;
    wp::float32 var_gravity_scale = _wp_args->gravity_scale;
    wp::int32 var_with_force = _wp_args->with_force;
    wp::array_t<wp::float32> var_grid_m = _wp_args->grid_m;
    wp::array_t<wp::vec_t<2, wp::float32>> var_grid_mv = _wp_args->grid_mv;
    wp::array_t<wp::vec_t<2, wp::float32>> var_grid_f = _wp_args->grid_f;
    GridSpec_2badfcc9 adj_grid = _wp_adj_args->grid;
    wp::array_t<SceneParams_cc0d9e86> adj_scenes = _wp_adj_args->scenes;
    wp::array_t<wp::int32> adj_scene_of = _wp_adj_args->scene_of;
    wp::array_t<wp::vec_t<2, wp::float32>> adj_x = _wp_adj_args->x;
    wp::array_t<wp::vec_t<2, wp::float32>> adj_v = _wp_adj_args->v;
    wp::array_t<wp::mat_t<2, 2, wp::float32>> adj_affine = _wp_adj_args->affine;
    wp::array_t<wp::vec_t<4, wp::float32>> adj_stress = _wp_adj_args->stress;
    wp::array_t<wp::float32> adj_volume = _wp_adj_args->volume;
    wp::array_t<wp::float32> adj_mass = _wp_adj_args->mass;
    wp::float32 adj_gravity_scale = _wp_adj_args->gravity_scale;
    wp::int32 adj_with_force = _wp_adj_args->with_force;
    wp::array_t<wp::float32> adj_grid_m = _wp_adj_args->grid_m;
    wp::array_t<wp::vec_t<2, wp::float32>> adj_grid_mv = _wp_adj_args->grid_mv;
    wp::array_t<wp::vec_t<2, wp::float32>> adj_grid_f = _wp_adj_args->grid_f;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::vec_t<2, wp::float32>* var_1;
    bool var_2;
    wp::vec_t<2, wp::float32> var_3;
    bool var_4;
    wp::int32* var_5;
    wp::int32 var_6;
    wp::int32 var_7;
    SceneParams_cc0d9e86* var_8;
    wp::vec_t<2, wp::float32>* var_9;
    wp::vec_t<2, wp::float32> var_10;
    wp::vec_t<2, wp::float32> var_11;
    wp::vec_t<2, wp::float32>* var_12;
    wp::vec_t<2, wp::float32> var_13;
    wp::vec_t<2, wp::float32> var_14;
    const wp::int32 var_15 = 0;
    wp::float32 var_16;
    const wp::int32 var_17 = 0;
    wp::vec_t<4, wp::float32> var_18;
    const wp::int32 var_19 = 1;
    wp::float32 var_20;
    wp::vec_t<4, wp::float32> var_21;
    const wp::int32 var_22 = 0;
    wp::float32 var_23;
    wp::vec_t<3, wp::float32> var_24;
    const wp::int32 var_25 = 1;
    wp::float32 var_26;
    wp::vec_t<3, wp::float32> var_27;
    const wp::int32 var_28 = 0;
    wp::float32 var_29;
    wp::int32 var_30;
    const wp::int32 var_31 = 0;
    wp::float32 var_32;
    wp::int32 var_33;
    wp::vec_t<4, wp::float32>* var_34;
    const wp::int32 var_35 = 0;
    wp::float32 var_36;
    wp::vec_t<4, wp::float32> var_37;
    wp::vec_t<4, wp::float32>* var_38;
    const wp::int32 var_39 = 2;
    wp::float32 var_40;
    wp::vec_t<4, wp::float32> var_41;
    wp::vec_t<4, wp::float32>* var_42;
    const wp::int32 var_43 = 2;
    wp::float32 var_44;
    wp::vec_t<4, wp::float32> var_45;
    wp::vec_t<4, wp::float32>* var_46;
    const wp::int32 var_47 = 1;
    wp::float32 var_48;
    wp::vec_t<4, wp::float32> var_49;
    wp::mat_t<2, 2, wp::float32> var_50;
    wp::float32* var_51;
    wp::float32 var_52;
    wp::float32 var_53;
    wp::float32* var_54;
    wp::float32 var_55;
    wp::float32 var_56;
    const wp::int32 var_57 = 0;
    const wp::int32 var_58 = 0;
    const wp::int32 var_59 = 1;
    wp::int32 var_60;
    wp::float32 var_61;
    const wp::int32 var_62 = 1;
    wp::int32 var_63;
    wp::float32 var_64;
    wp::float32 var_65;
    wp::float32 var_66;
    const wp::int32 var_67 = 1;
    wp::int32 var_68;
    wp::float32 var_69;
    wp::float32 var_70;
    const wp::int32 var_71 = 1;
    wp::int32 var_72;
    wp::float32 var_73;
    wp::float32 var_74;
    wp::float32 var_75;
    wp::vec_t<2, wp::float32> var_76;
    wp::float32* var_77;
    wp::vec_t<2, wp::float32> var_78;
    wp::float32 var_79;
    wp::int32 var_80;
    wp::int32* var_81;
    wp::int32 var_82;
    wp::int32 var_83;
    wp::float32 var_84;
    wp::int32 var_85;
    wp::int32* var_86;
    wp::int32 var_87;
    wp::int32 var_88;
    wp::float32 var_89;
    wp::vec_t<2, wp::float32> var_90;
    wp::float32* var_91;
    wp::vec_t<2, wp::float32> var_92;
    wp::float32 var_93;
    wp::int32 var_94;
    wp::int32 var_95;
    wp::int32 var_96;
    wp::float32 var_97;
    wp::float32 var_98;
    wp::float32 var_99;
    wp::vec_t<2, wp::float32>* var_100;
    wp::mat_t<2, 2, wp::float32>* var_101;
    wp::vec_t<2, wp::float32>* var_102;
    wp::vec_t<2, wp::float32> var_103;
    wp::vec_t<2, wp::float32> var_104;
    wp::vec_t<2, wp::float32> var_105;
    wp::mat_t<2, 2, wp::float32> var_106;
    wp::vec_t<2, wp::float32> var_107;
    wp::vec_t<2, wp::float32> var_108;
    wp::vec_t<2, wp::float32> var_109;
    wp::vec_t<2, wp::float32> var_110;
    const wp::int32 var_111 = 1;
    bool var_112;
    wp::float32 var_113;
    wp::vec_t<2, wp::float32> var_114;
    wp::vec_t<2, wp::float32> var_115;
    wp::float32 var_116;
    wp::vec_t<2, wp::float32> var_117;
    wp::vec_t<2, wp::float32> var_118;
    wp::vec_t<2, wp::float32> var_119;
    const wp::int32 var_120 = 1;
    const wp::int32 var_121 = 1;
    wp::int32 var_122;
    wp::float32 var_123;
    const wp::int32 var_124 = 1;
    wp::int32 var_125;
    wp::float32 var_126;
    wp::float32 var_127;
    wp::float32 var_128;
    const wp::int32 var_129 = 1;
    wp::int32 var_130;
    wp::float32 var_131;
    wp::float32 var_132;
    const wp::int32 var_133 = 1;
    wp::int32 var_134;
    wp::float32 var_135;
    wp::float32 var_136;
    wp::float32 var_137;
    wp::vec_t<2, wp::float32> var_138;
    wp::float32* var_139;
    wp::vec_t<2, wp::float32> var_140;
    wp::float32 var_141;
    wp::int32 var_142;
    wp::int32* var_143;
    wp::int32 var_144;
    wp::int32 var_145;
    wp::float32 var_146;
    wp::int32 var_147;
    wp::int32* var_148;
    wp::int32 var_149;
    wp::int32 var_150;
    wp::float32 var_151;
    wp::vec_t<2, wp::float32> var_152;
    wp::float32* var_153;
    wp::vec_t<2, wp::float32> var_154;
    wp::float32 var_155;
    wp::int32 var_156;
    wp::int32 var_157;
    wp::int32 var_158;
    wp::float32 var_159;
    wp::float32 var_160;
    wp::float32 var_161;
    wp::vec_t<2, wp::float32>* var_162;
    wp::mat_t<2, 2, wp::float32>* var_163;
    wp::vec_t<2, wp::float32>* var_164;
    wp::vec_t<2, wp::float32> var_165;
    wp::vec_t<2, wp::float32> var_166;
    wp::vec_t<2, wp::float32> var_167;
    wp::mat_t<2, 2, wp::float32> var_168;
    wp::vec_t<2, wp::float32> var_169;
    wp::vec_t<2, wp::float32> var_170;
    wp::vec_t<2, wp::float32> var_171;
    wp::vec_t<2, wp::float32> var_172;
    const wp::int32 var_173 = 1;
    bool var_174;
    wp::float32 var_175;
    wp::vec_t<2, wp::float32> var_176;
    wp::vec_t<2, wp::float32> var_177;
    wp::float32 var_178;
    wp::vec_t<2, wp::float32> var_179;
    wp::vec_t<2, wp::float32> var_180;
    wp::vec_t<2, wp::float32> var_181;
    const wp::int32 var_182 = 1;
    const wp::int32 var_183 = 0;
    const wp::int32 var_184 = 1;
    wp::int32 var_185;
    wp::float32 var_186;
    const wp::int32 var_187 = 1;
    wp::int32 var_188;
    wp::float32 var_189;
    wp::float32 var_190;
    wp::float32 var_191;
    const wp::int32 var_192 = 1;
    wp::int32 var_193;
    wp::float32 var_194;
    wp::float32 var_195;
    const wp::int32 var_196 = 1;
    wp::int32 var_197;
    wp::float32 var_198;
    wp::float32 var_199;
    wp::float32 var_200;
    wp::vec_t<2, wp::float32> var_201;
    wp::float32* var_202;
    wp::vec_t<2, wp::float32> var_203;
    wp::float32 var_204;
    wp::int32 var_205;
    wp::int32* var_206;
    wp::int32 var_207;
    wp::int32 var_208;
    wp::float32 var_209;
    wp::int32 var_210;
    wp::int32* var_211;
    wp::int32 var_212;
    wp::int32 var_213;
    wp::float32 var_214;
    wp::vec_t<2, wp::float32> var_215;
    wp::float32* var_216;
    wp::vec_t<2, wp::float32> var_217;
    wp::float32 var_218;
    wp::int32 var_219;
    wp::int32 var_220;
    wp::int32 var_221;
    wp::float32 var_222;
    wp::float32 var_223;
    wp::float32 var_224;
    wp::vec_t<2, wp::float32>* var_225;
    wp::mat_t<2, 2, wp::float32>* var_226;
    wp::vec_t<2, wp::float32>* var_227;
    wp::vec_t<2, wp::float32> var_228;
    wp::vec_t<2, wp::float32> var_229;
    wp::vec_t<2, wp::float32> var_230;
    wp::mat_t<2, 2, wp::float32> var_231;
    wp::vec_t<2, wp::float32> var_232;
    wp::vec_t<2, wp::float32> var_233;
    wp::vec_t<2, wp::float32> var_234;
    wp::vec_t<2, wp::float32> var_235;
    const wp::int32 var_236 = 1;
    bool var_237;
    wp::float32 var_238;
    wp::vec_t<2, wp::float32> var_239;
    wp::vec_t<2, wp::float32> var_240;
    wp::float32 var_241;
    wp::vec_t<2, wp::float32> var_242;
    wp::vec_t<2, wp::float32> var_243;
    wp::vec_t<2, wp::float32> var_244;
    const wp::int32 var_245 = 1;
    const wp::int32 var_246 = 1;
    wp::int32 var_247;
    wp::float32 var_248;
    const wp::int32 var_249 = 1;
    wp::int32 var_250;
    wp::float32 var_251;
    wp::float32 var_252;
    wp::float32 var_253;
    const wp::int32 var_254 = 1;
    wp::int32 var_255;
    wp::float32 var_256;
    wp::float32 var_257;
    const wp::int32 var_258 = 1;
    wp::int32 var_259;
    wp::float32 var_260;
    wp::float32 var_261;
    wp::float32 var_262;
    wp::vec_t<2, wp::float32> var_263;
    wp::float32* var_264;
    wp::vec_t<2, wp::float32> var_265;
    wp::float32 var_266;
    wp::int32 var_267;
    wp::int32* var_268;
    wp::int32 var_269;
    wp::int32 var_270;
    wp::float32 var_271;
    wp::int32 var_272;
    wp::int32* var_273;
    wp::int32 var_274;
    wp::int32 var_275;
    wp::float32 var_276;
    wp::vec_t<2, wp::float32> var_277;
    wp::float32* var_278;
    wp::vec_t<2, wp::float32> var_279;
    wp::float32 var_280;
    wp::int32 var_281;
    wp::int32 var_282;
    wp::int32 var_283;
    wp::float32 var_284;
    wp::float32 var_285;
    wp::float32 var_286;
    wp::vec_t<2, wp::float32>* var_287;
    wp::mat_t<2, 2, wp::float32>* var_288;
    wp::vec_t<2, wp::float32>* var_289;
    wp::vec_t<2, wp::float32> var_290;
    wp::vec_t<2, wp::float32> var_291;
    wp::vec_t<2, wp::float32> var_292;
    wp::mat_t<2, 2, wp::float32> var_293;
    wp::vec_t<2, wp::float32> var_294;
    wp::vec_t<2, wp::float32> var_295;
    wp::vec_t<2, wp::float32> var_296;
    wp::vec_t<2, wp::float32> var_297;
    const wp::int32 var_298 = 1;
    bool var_299;
    wp::float32 var_300;
    wp::vec_t<2, wp::float32> var_301;
    wp::vec_t<2, wp::float32> var_302;
    wp::float32 var_303;
    wp::vec_t<2, wp::float32> var_304;
    wp::vec_t<2, wp::float32> var_305;
    wp::vec_t<2, wp::float32> var_306;
    //---------
    // dual vars
    wp::int32 adj_0 = {};
    wp::vec_t<2, wp::float32> adj_1 = {};
    bool adj_2 = {};
    wp::vec_t<2, wp::float32> adj_3 = {};
    bool adj_4 = {};
    wp::int32 adj_5 = {};
    wp::int32 adj_6 = {};
    wp::int32 adj_7 = {};
    SceneParams_cc0d9e86 adj_8 = {};
    wp::vec_t<2, wp::float32> adj_9 = {};
    wp::vec_t<2, wp::float32> adj_10 = {};
    wp::vec_t<2, wp::float32> adj_11 = {};
    wp::vec_t<2, wp::float32> adj_12 = {};
    wp::vec_t<2, wp::float32> adj_13 = {};
    wp::vec_t<2, wp::float32> adj_14 = {};
    wp::int32 adj_15 = {};
    wp::float32 adj_16 = {};
    wp::int32 adj_17 = {};
    wp::vec_t<4, wp::float32> adj_18 = {};
    wp::int32 adj_19 = {};
    wp::float32 adj_20 = {};
    wp::vec_t<4, wp::float32> adj_21 = {};
    wp::int32 adj_22 = {};
    wp::float32 adj_23 = {};
    wp::vec_t<3, wp::float32> adj_24 = {};
    wp::int32 adj_25 = {};
    wp::float32 adj_26 = {};
    wp::vec_t<3, wp::float32> adj_27 = {};
    wp::int32 adj_28 = {};
    wp::float32 adj_29 = {};
    wp::int32 adj_30 = {};
    wp::int32 adj_31 = {};
    wp::float32 adj_32 = {};
    wp::int32 adj_33 = {};
    wp::vec_t<4, wp::float32> adj_34 = {};
    wp::int32 adj_35 = {};
    wp::float32 adj_36 = {};
    wp::vec_t<4, wp::float32> adj_37 = {};
    wp::vec_t<4, wp::float32> adj_38 = {};
    wp::int32 adj_39 = {};
    wp::float32 adj_40 = {};
    wp::vec_t<4, wp::float32> adj_41 = {};
    wp::vec_t<4, wp::float32> adj_42 = {};
    wp::int32 adj_43 = {};
    wp::float32 adj_44 = {};
    wp::vec_t<4, wp::float32> adj_45 = {};
    wp::vec_t<4, wp::float32> adj_46 = {};
    wp::int32 adj_47 = {};
    wp::float32 adj_48 = {};
    wp::vec_t<4, wp::float32> adj_49 = {};
    wp::mat_t<2, 2, wp::float32> adj_50 = {};
    wp::float32 adj_51 = {};
    wp::float32 adj_52 = {};
    wp::float32 adj_53 = {};
    wp::float32 adj_54 = {};
    wp::float32 adj_55 = {};
    wp::float32 adj_56 = {};
    wp::int32 adj_57 = {};
    wp::int32 adj_58 = {};
    wp::int32 adj_59 = {};
    wp::int32 adj_60 = {};
    wp::float32 adj_61 = {};
    wp::int32 adj_62 = {};
    wp::int32 adj_63 = {};
    wp::float32 adj_64 = {};
    wp::float32 adj_65 = {};
    wp::float32 adj_66 = {};
    wp::int32 adj_67 = {};
    wp::int32 adj_68 = {};
    wp::float32 adj_69 = {};
    wp::float32 adj_70 = {};
    wp::int32 adj_71 = {};
    wp::int32 adj_72 = {};
    wp::float32 adj_73 = {};
    wp::float32 adj_74 = {};
    wp::float32 adj_75 = {};
    wp::vec_t<2, wp::float32> adj_76 = {};
    wp::float32 adj_77 = {};
    wp::vec_t<2, wp::float32> adj_78 = {};
    wp::float32 adj_79 = {};
    wp::int32 adj_80 = {};
    wp::int32 adj_81 = {};
    wp::int32 adj_82 = {};
    wp::int32 adj_83 = {};
    wp::float32 adj_84 = {};
    wp::int32 adj_85 = {};
    wp::int32 adj_86 = {};
    wp::int32 adj_87 = {};
    wp::int32 adj_88 = {};
    wp::float32 adj_89 = {};
    wp::vec_t<2, wp::float32> adj_90 = {};
    wp::float32 adj_91 = {};
    wp::vec_t<2, wp::float32> adj_92 = {};
    wp::float32 adj_93 = {};
    wp::int32 adj_94 = {};
    wp::int32 adj_95 = {};
    wp::int32 adj_96 = {};
    wp::float32 adj_97 = {};
    wp::float32 adj_98 = {};
    wp::float32 adj_99 = {};
    wp::vec_t<2, wp::float32> adj_100 = {};
    wp::mat_t<2, 2, wp::float32> adj_101 = {};
    wp::vec_t<2, wp::float32> adj_102 = {};
    wp::vec_t<2, wp::float32> adj_103 = {};
    wp::vec_t<2, wp::float32> adj_104 = {};
    wp::vec_t<2, wp::float32> adj_105 = {};
    wp::mat_t<2, 2, wp::float32> adj_106 = {};
    wp::vec_t<2, wp::float32> adj_107 = {};
    wp::vec_t<2, wp::float32> adj_108 = {};
    wp::vec_t<2, wp::float32> adj_109 = {};
    wp::vec_t<2, wp::float32> adj_110 = {};
    wp::int32 adj_111 = {};
    bool adj_112 = {};
    wp::float32 adj_113 = {};
    wp::vec_t<2, wp::float32> adj_114 = {};
    wp::vec_t<2, wp::float32> adj_115 = {};
    wp::float32 adj_116 = {};
    wp::vec_t<2, wp::float32> adj_117 = {};
    wp::vec_t<2, wp::float32> adj_118 = {};
    wp::vec_t<2, wp::float32> adj_119 = {};
    wp::int32 adj_120 = {};
    wp::int32 adj_121 = {};
    wp::int32 adj_122 = {};
    wp::float32 adj_123 = {};
    wp::int32 adj_124 = {};
    wp::int32 adj_125 = {};
    wp::float32 adj_126 = {};
    wp::float32 adj_127 = {};
    wp::float32 adj_128 = {};
    wp::int32 adj_129 = {};
    wp::int32 adj_130 = {};
    wp::float32 adj_131 = {};
    wp::float32 adj_132 = {};
    wp::int32 adj_133 = {};
    wp::int32 adj_134 = {};
    wp::float32 adj_135 = {};
    wp::float32 adj_136 = {};
    wp::float32 adj_137 = {};
    wp::vec_t<2, wp::float32> adj_138 = {};
    wp::float32 adj_139 = {};
    wp::vec_t<2, wp::float32> adj_140 = {};
    wp::float32 adj_141 = {};
    wp::int32 adj_142 = {};
    wp::int32 adj_143 = {};
    wp::int32 adj_144 = {};
    wp::int32 adj_145 = {};
    wp::float32 adj_146 = {};
    wp::int32 adj_147 = {};
    wp::int32 adj_148 = {};
    wp::int32 adj_149 = {};
    wp::int32 adj_150 = {};
    wp::float32 adj_151 = {};
    wp::vec_t<2, wp::float32> adj_152 = {};
    wp::float32 adj_153 = {};
    wp::vec_t<2, wp::float32> adj_154 = {};
    wp::float32 adj_155 = {};
    wp::int32 adj_156 = {};
    wp::int32 adj_157 = {};
    wp::int32 adj_158 = {};
    wp::float32 adj_159 = {};
    wp::float32 adj_160 = {};
    wp::float32 adj_161 = {};
    wp::vec_t<2, wp::float32> adj_162 = {};
    wp::mat_t<2, 2, wp::float32> adj_163 = {};
    wp::vec_t<2, wp::float32> adj_164 = {};
    wp::vec_t<2, wp::float32> adj_165 = {};
    wp::vec_t<2, wp::float32> adj_166 = {};
    wp::vec_t<2, wp::float32> adj_167 = {};
    wp::mat_t<2, 2, wp::float32> adj_168 = {};
    wp::vec_t<2, wp::float32> adj_169 = {};
    wp::vec_t<2, wp::float32> adj_170 = {};
    wp::vec_t<2, wp::float32> adj_171 = {};
    wp::vec_t<2, wp::float32> adj_172 = {};
    wp::int32 adj_173 = {};
    bool adj_174 = {};
    wp::float32 adj_175 = {};
    wp::vec_t<2, wp::float32> adj_176 = {};
    wp::vec_t<2, wp::float32> adj_177 = {};
    wp::float32 adj_178 = {};
    wp::vec_t<2, wp::float32> adj_179 = {};
    wp::vec_t<2, wp::float32> adj_180 = {};
    wp::vec_t<2, wp::float32> adj_181 = {};
    wp::int32 adj_182 = {};
    wp::int32 adj_183 = {};
    wp::int32 adj_184 = {};
    wp::int32 adj_185 = {};
    wp::float32 adj_186 = {};
    wp::int32 adj_187 = {};
    wp::int32 adj_188 = {};
    wp::float32 adj_189 = {};
    wp::float32 adj_190 = {};
    wp::float32 adj_191 = {};
    wp::int32 adj_192 = {};
    wp::int32 adj_193 = {};
    wp::float32 adj_194 = {};
    wp::float32 adj_195 = {};
    wp::int32 adj_196 = {};
    wp::int32 adj_197 = {};
    wp::float32 adj_198 = {};
    wp::float32 adj_199 = {};
    wp::float32 adj_200 = {};
    wp::vec_t<2, wp::float32> adj_201 = {};
    wp::float32 adj_202 = {};
    wp::vec_t<2, wp::float32> adj_203 = {};
    wp::float32 adj_204 = {};
    wp::int32 adj_205 = {};
    wp::int32 adj_206 = {};
    wp::int32 adj_207 = {};
    wp::int32 adj_208 = {};
    wp::float32 adj_209 = {};
    wp::int32 adj_210 = {};
    wp::int32 adj_211 = {};
    wp::int32 adj_212 = {};
    wp::int32 adj_213 = {};
    wp::float32 adj_214 = {};
    wp::vec_t<2, wp::float32> adj_215 = {};
    wp::float32 adj_216 = {};
    wp::vec_t<2, wp::float32> adj_217 = {};
    wp::float32 adj_218 = {};
    wp::int32 adj_219 = {};
    wp::int32 adj_220 = {};
    wp::int32 adj_221 = {};
    wp::float32 adj_222 = {};
    wp::float32 adj_223 = {};
    wp::float32 adj_224 = {};
    wp::vec_t<2, wp::float32> adj_225 = {};
    wp::mat_t<2, 2, wp::float32> adj_226 = {};
    wp::vec_t<2, wp::float32> adj_227 = {};
    wp::vec_t<2, wp::float32> adj_228 = {};
    wp::vec_t<2, wp::float32> adj_229 = {};
    wp::vec_t<2, wp::float32> adj_230 = {};
    wp::mat_t<2, 2, wp::float32> adj_231 = {};
    wp::vec_t<2, wp::float32> adj_232 = {};
    wp::vec_t<2, wp::float32> adj_233 = {};
    wp::vec_t<2, wp::float32> adj_234 = {};
    wp::vec_t<2, wp::float32> adj_235 = {};
    wp::int32 adj_236 = {};
    bool adj_237 = {};
    wp::float32 adj_238 = {};
    wp::vec_t<2, wp::float32> adj_239 = {};
    wp::vec_t<2, wp::float32> adj_240 = {};
    wp::float32 adj_241 = {};
    wp::vec_t<2, wp::float32> adj_242 = {};
    wp::vec_t<2, wp::float32> adj_243 = {};
    wp::vec_t<2, wp::float32> adj_244 = {};
    wp::int32 adj_245 = {};
    wp::int32 adj_246 = {};
    wp::int32 adj_247 = {};
    wp::float32 adj_248 = {};
    wp::int32 adj_249 = {};
    wp::int32 adj_250 = {};
    wp::float32 adj_251 = {};
    wp::float32 adj_252 = {};
    wp::float32 adj_253 = {};
    wp::int32 adj_254 = {};
    wp::int32 adj_255 = {};
    wp::float32 adj_256 = {};
    wp::float32 adj_257 = {};
    wp::int32 adj_258 = {};
    wp::int32 adj_259 = {};
    wp::float32 adj_260 = {};
    wp::float32 adj_261 = {};
    wp::float32 adj_262 = {};
    wp::vec_t<2, wp::float32> adj_263 = {};
    wp::float32 adj_264 = {};
    wp::vec_t<2, wp::float32> adj_265 = {};
    wp::float32 adj_266 = {};
    wp::int32 adj_267 = {};
    wp::int32 adj_268 = {};
    wp::int32 adj_269 = {};
    wp::int32 adj_270 = {};
    wp::float32 adj_271 = {};
    wp::int32 adj_272 = {};
    wp::int32 adj_273 = {};
    wp::int32 adj_274 = {};
    wp::int32 adj_275 = {};
    wp::float32 adj_276 = {};
    wp::vec_t<2, wp::float32> adj_277 = {};
    wp::float32 adj_278 = {};
    wp::vec_t<2, wp::float32> adj_279 = {};
    wp::float32 adj_280 = {};
    wp::int32 adj_281 = {};
    wp::int32 adj_282 = {};
    wp::int32 adj_283 = {};
    wp::float32 adj_284 = {};
    wp::float32 adj_285 = {};
    wp::float32 adj_286 = {};
    wp::vec_t<2, wp::float32> adj_287 = {};
    wp::mat_t<2, 2, wp::float32> adj_288 = {};
    wp::vec_t<2, wp::float32> adj_289 = {};
    wp::vec_t<2, wp::float32> adj_290 = {};
    wp::vec_t<2, wp::float32> adj_291 = {};
    wp::vec_t<2, wp::float32> adj_292 = {};
    wp::mat_t<2, 2, wp::float32> adj_293 = {};
    wp::vec_t<2, wp::float32> adj_294 = {};
    wp::vec_t<2, wp::float32> adj_295 = {};
    wp::vec_t<2, wp::float32> adj_296 = {};
    wp::vec_t<2, wp::float32> adj_297 = {};
    wp::int32 adj_298 = {};
    bool adj_299 = {};
    wp::float32 adj_300 = {};
    wp::vec_t<2, wp::float32> adj_301 = {};
    wp::vec_t<2, wp::float32> adj_302 = {};
    wp::float32 adj_303 = {};
    wp::vec_t<2, wp::float32> adj_304 = {};
    wp::vec_t<2, wp::float32> adj_305 = {};
    wp::vec_t<2, wp::float32> adj_306 = {};
    //---------
    // forward
    // def p2g(                                                                               <L 187>
    // p = wp.tid()                                                                           <L 204>
    var_0 = builtin_tid1d();
    // if not within_grid(x[p], grid):                                                        <L 205>
    var_1 = wp::address(var_x, var_0);
    var_3 = wp::load(var_1);
    var_2 = within_grid_0(var_3, var_grid);
    var_4 = wp::unot(var_2);
    if (var_4) {
        // return                                                                             <L 206>
        goto label0;
    }
    // s = scene_of[p]                                                                        <L 207>
    var_5 = wp::address(var_scene_of, var_0);
    var_7 = wp::load(var_5);
    var_6 = wp::copy(var_7);
    // g = scenes[s].gravity * gravity_scale                                                  <L 208>
    var_8 = wp::address(var_scenes, var_6);
    var_9 = &(((*wp::address(var_scenes, var_6))).gravity);
    var_11 = wp::load(var_9);
    var_10 = wp::mul(var_11, var_gravity_scale);
    // fx = grid_coord(x[p], grid)                                                            <L 209>
    var_12 = wp::address(var_x, var_0);
    var_14 = wp::load(var_12);
    var_13 = grid_coord_0(var_14, var_grid);
    // wx = shape_weights(fx[0], SHAPE)                                                       <L 210>
    var_16 = wp::extract(var_13, var_15);
    var_18 = shape_weights_0(var_16, var_17);
    // wy = shape_weights(fx[1], SHAPE)                                                       <L 211>
    var_20 = wp::extract(var_13, var_19);
    var_21 = shape_weights_0(var_20, var_17);
    // gx = shape_grads(fx[0], SHAPE)                                                         <L 212>
    var_23 = wp::extract(var_13, var_22);
    var_24 = shape_grads_0(var_23, var_17);
    // gy = shape_grads(fx[1], SHAPE)                                                         <L 213>
    var_26 = wp::extract(var_13, var_25);
    var_27 = shape_grads_0(var_26, var_17);
    // bx = int(wx[0])                                                                        <L 214>
    var_29 = wp::extract(var_18, var_28);
    var_30 = wp::int(var_29);
    // by = int(wy[0])                                                                        <L 215>
    var_32 = wp::extract(var_21, var_31);
    var_33 = wp::int(var_32);
    // sig = wp.mat22(stress[p][0], stress[p][2], stress[p][2], stress[p][1])                 <L 216>
    var_34 = wp::address(var_stress, var_0);
    var_37 = wp::load(var_34);
    var_36 = wp::extract(var_37, var_35);
    var_38 = wp::address(var_stress, var_0);
    var_41 = wp::load(var_38);
    var_40 = wp::extract(var_41, var_39);
    var_42 = wp::address(var_stress, var_0);
    var_45 = wp::load(var_42);
    var_44 = wp::extract(var_45, var_43);
    var_46 = wp::address(var_stress, var_0);
    var_49 = wp::load(var_46);
    var_48 = wp::extract(var_49, var_47);
    var_50 = wp::mat_t<2, 2, wp::float32>(var_36, var_40, var_44, var_48);
    // mp = mass[p]                                                                           <L 217>
    var_51 = wp::address(var_mass, var_0);
    var_53 = wp::load(var_51);
    var_52 = wp::copy(var_53);
    // vol = volume[p]                                                                        <L 218>
    var_54 = wp::address(var_volume, var_0);
    var_56 = wp::load(var_54);
    var_55 = wp::copy(var_56);
    // for a in range(SUPPORT):                                                               <L 219>
    // for b in range(SUPPORT):                                                               <L 220>
    // w = wx[a + 1] * wy[b + 1]                                                              <L 221>
    var_60 = wp::add(var_57, var_59);
    var_61 = wp::extract(var_18, var_60);
    var_63 = wp::add(var_58, var_62);
    var_64 = wp::extract(var_21, var_63);
    var_65 = wp::mul(var_61, var_64);
    // grad = wp.vec2(gx[a] * wy[b + 1], wx[a + 1] * gy[b]) * grid.inv_dx                     <L 222>
    var_66 = wp::extract(var_24, var_57);
    var_68 = wp::add(var_58, var_67);
    var_69 = wp::extract(var_21, var_68);
    var_70 = wp::mul(var_66, var_69);
    var_72 = wp::add(var_57, var_71);
    var_73 = wp::extract(var_18, var_72);
    var_74 = wp::extract(var_27, var_58);
    var_75 = wp::mul(var_73, var_74);
    var_76 = wp::vec_t<2, wp::float32>(var_70, var_75);
    var_77 = &((var_grid).inv_dx);
    var_79 = wp::load(var_77);
    var_78 = wp::mul(var_76, var_79);
    // xi = wp.vec2(float(bx + a - grid.pad), float(by + b - grid.pad)) * grid.dx             <L 223>
    var_80 = wp::add(var_30, var_57);
    var_81 = &((var_grid).pad);
    var_83 = wp::load(var_81);
    var_82 = wp::sub(var_80, var_83);
    var_84 = wp::float(var_82);
    var_85 = wp::add(var_33, var_58);
    var_86 = &((var_grid).pad);
    var_88 = wp::load(var_86);
    var_87 = wp::sub(var_85, var_88);
    var_89 = wp::float(var_87);
    var_90 = wp::vec_t<2, wp::float32>(var_84, var_89);
    var_91 = &((var_grid).dx);
    var_93 = wp::load(var_91);
    var_92 = wp::mul(var_90, var_93);
    // idx = node_index(s, bx + a, by + b, grid)                                              <L 224>
    var_94 = wp::add(var_30, var_57);
    var_95 = wp::add(var_33, var_58);
    var_96 = node_index_0(var_6, var_94, var_95, var_grid);
    // wp.atomic_add(grid_m, idx, w * mp)                                                     <L 225>
    var_97 = wp::mul(var_65, var_52);
    // var_98 = wp::atomic_add(var_grid_m, var_96, var_97);
    // wp.atomic_add(grid_mv, idx, w * mp * (v[p] + affine[p] * (xi - x[p])))                 <L 226>
    var_99 = wp::mul(var_65, var_52);
    var_100 = wp::address(var_v, var_0);
    var_101 = wp::address(var_affine, var_0);
    var_102 = wp::address(var_x, var_0);
    var_104 = wp::load(var_102);
    var_103 = wp::sub(var_92, var_104);
    var_106 = wp::load(var_101);
    var_105 = wp::mul(var_106, var_103);
    var_108 = wp::load(var_100);
    var_107 = wp::add(var_108, var_105);
    var_109 = wp::mul(var_99, var_107);
    // var_110 = wp::atomic_add(var_grid_mv, var_96, var_109);
    // if with_force == 1:                                                                    <L 227>
    var_112 = (var_with_force == var_111);
    if (var_112) {
        // wp.atomic_add(grid_f, idx, -vol * (sig * grad) + w * mp * g)                       <L 228>
        var_113 = wp::neg(var_55);
        var_114 = wp::mul(var_50, var_78);
        var_115 = wp::mul(var_113, var_114);
        var_116 = wp::mul(var_65, var_52);
        var_117 = wp::mul(var_116, var_10);
        var_118 = wp::add(var_115, var_117);
        // var_119 = wp::atomic_add(var_grid_f, var_96, var_118);
    }
    // w = wx[a + 1] * wy[b + 1]                                                              <L 221>
    var_122 = wp::add(var_57, var_121);
    var_123 = wp::extract(var_18, var_122);
    var_125 = wp::add(var_120, var_124);
    var_126 = wp::extract(var_21, var_125);
    var_127 = wp::mul(var_123, var_126);
    // grad = wp.vec2(gx[a] * wy[b + 1], wx[a + 1] * gy[b]) * grid.inv_dx                     <L 222>
    var_128 = wp::extract(var_24, var_57);
    var_130 = wp::add(var_120, var_129);
    var_131 = wp::extract(var_21, var_130);
    var_132 = wp::mul(var_128, var_131);
    var_134 = wp::add(var_57, var_133);
    var_135 = wp::extract(var_18, var_134);
    var_136 = wp::extract(var_27, var_120);
    var_137 = wp::mul(var_135, var_136);
    var_138 = wp::vec_t<2, wp::float32>(var_132, var_137);
    var_139 = &((var_grid).inv_dx);
    var_141 = wp::load(var_139);
    var_140 = wp::mul(var_138, var_141);
    // xi = wp.vec2(float(bx + a - grid.pad), float(by + b - grid.pad)) * grid.dx             <L 223>
    var_142 = wp::add(var_30, var_57);
    var_143 = &((var_grid).pad);
    var_145 = wp::load(var_143);
    var_144 = wp::sub(var_142, var_145);
    var_146 = wp::float(var_144);
    var_147 = wp::add(var_33, var_120);
    var_148 = &((var_grid).pad);
    var_150 = wp::load(var_148);
    var_149 = wp::sub(var_147, var_150);
    var_151 = wp::float(var_149);
    var_152 = wp::vec_t<2, wp::float32>(var_146, var_151);
    var_153 = &((var_grid).dx);
    var_155 = wp::load(var_153);
    var_154 = wp::mul(var_152, var_155);
    // idx = node_index(s, bx + a, by + b, grid)                                              <L 224>
    var_156 = wp::add(var_30, var_57);
    var_157 = wp::add(var_33, var_120);
    var_158 = node_index_0(var_6, var_156, var_157, var_grid);
    // wp.atomic_add(grid_m, idx, w * mp)                                                     <L 225>
    var_159 = wp::mul(var_127, var_52);
    // var_160 = wp::atomic_add(var_grid_m, var_158, var_159);
    // wp.atomic_add(grid_mv, idx, w * mp * (v[p] + affine[p] * (xi - x[p])))                 <L 226>
    var_161 = wp::mul(var_127, var_52);
    var_162 = wp::address(var_v, var_0);
    var_163 = wp::address(var_affine, var_0);
    var_164 = wp::address(var_x, var_0);
    var_166 = wp::load(var_164);
    var_165 = wp::sub(var_154, var_166);
    var_168 = wp::load(var_163);
    var_167 = wp::mul(var_168, var_165);
    var_170 = wp::load(var_162);
    var_169 = wp::add(var_170, var_167);
    var_171 = wp::mul(var_161, var_169);
    // var_172 = wp::atomic_add(var_grid_mv, var_158, var_171);
    // if with_force == 1:                                                                    <L 227>
    var_174 = (var_with_force == var_173);
    if (var_174) {
        // wp.atomic_add(grid_f, idx, -vol * (sig * grad) + w * mp * g)                       <L 228>
        var_175 = wp::neg(var_55);
        var_176 = wp::mul(var_50, var_140);
        var_177 = wp::mul(var_175, var_176);
        var_178 = wp::mul(var_127, var_52);
        var_179 = wp::mul(var_178, var_10);
        var_180 = wp::add(var_177, var_179);
        // var_181 = wp::atomic_add(var_grid_f, var_158, var_180);
    }
    // for b in range(SUPPORT):                                                               <L 220>
    // w = wx[a + 1] * wy[b + 1]                                                              <L 221>
    var_185 = wp::add(var_182, var_184);
    var_186 = wp::extract(var_18, var_185);
    var_188 = wp::add(var_183, var_187);
    var_189 = wp::extract(var_21, var_188);
    var_190 = wp::mul(var_186, var_189);
    // grad = wp.vec2(gx[a] * wy[b + 1], wx[a + 1] * gy[b]) * grid.inv_dx                     <L 222>
    var_191 = wp::extract(var_24, var_182);
    var_193 = wp::add(var_183, var_192);
    var_194 = wp::extract(var_21, var_193);
    var_195 = wp::mul(var_191, var_194);
    var_197 = wp::add(var_182, var_196);
    var_198 = wp::extract(var_18, var_197);
    var_199 = wp::extract(var_27, var_183);
    var_200 = wp::mul(var_198, var_199);
    var_201 = wp::vec_t<2, wp::float32>(var_195, var_200);
    var_202 = &((var_grid).inv_dx);
    var_204 = wp::load(var_202);
    var_203 = wp::mul(var_201, var_204);
    // xi = wp.vec2(float(bx + a - grid.pad), float(by + b - grid.pad)) * grid.dx             <L 223>
    var_205 = wp::add(var_30, var_182);
    var_206 = &((var_grid).pad);
    var_208 = wp::load(var_206);
    var_207 = wp::sub(var_205, var_208);
    var_209 = wp::float(var_207);
    var_210 = wp::add(var_33, var_183);
    var_211 = &((var_grid).pad);
    var_213 = wp::load(var_211);
    var_212 = wp::sub(var_210, var_213);
    var_214 = wp::float(var_212);
    var_215 = wp::vec_t<2, wp::float32>(var_209, var_214);
    var_216 = &((var_grid).dx);
    var_218 = wp::load(var_216);
    var_217 = wp::mul(var_215, var_218);
    // idx = node_index(s, bx + a, by + b, grid)                                              <L 224>
    var_219 = wp::add(var_30, var_182);
    var_220 = wp::add(var_33, var_183);
    var_221 = node_index_0(var_6, var_219, var_220, var_grid);
    // wp.atomic_add(grid_m, idx, w * mp)                                                     <L 225>
    var_222 = wp::mul(var_190, var_52);
    // var_223 = wp::atomic_add(var_grid_m, var_221, var_222);
    // wp.atomic_add(grid_mv, idx, w * mp * (v[p] + affine[p] * (xi - x[p])))                 <L 226>
    var_224 = wp::mul(var_190, var_52);
    var_225 = wp::address(var_v, var_0);
    var_226 = wp::address(var_affine, var_0);
    var_227 = wp::address(var_x, var_0);
    var_229 = wp::load(var_227);
    var_228 = wp::sub(var_217, var_229);
    var_231 = wp::load(var_226);
    var_230 = wp::mul(var_231, var_228);
    var_233 = wp::load(var_225);
    var_232 = wp::add(var_233, var_230);
    var_234 = wp::mul(var_224, var_232);
    // var_235 = wp::atomic_add(var_grid_mv, var_221, var_234);
    // if with_force == 1:                                                                    <L 227>
    var_237 = (var_with_force == var_236);
    if (var_237) {
        // wp.atomic_add(grid_f, idx, -vol * (sig * grad) + w * mp * g)                       <L 228>
        var_238 = wp::neg(var_55);
        var_239 = wp::mul(var_50, var_203);
        var_240 = wp::mul(var_238, var_239);
        var_241 = wp::mul(var_190, var_52);
        var_242 = wp::mul(var_241, var_10);
        var_243 = wp::add(var_240, var_242);
        // var_244 = wp::atomic_add(var_grid_f, var_221, var_243);
    }
    // w = wx[a + 1] * wy[b + 1]                                                              <L 221>
    var_247 = wp::add(var_182, var_246);
    var_248 = wp::extract(var_18, var_247);
    var_250 = wp::add(var_245, var_249);
    var_251 = wp::extract(var_21, var_250);
    var_252 = wp::mul(var_248, var_251);
    // grad = wp.vec2(gx[a] * wy[b + 1], wx[a + 1] * gy[b]) * grid.inv_dx                     <L 222>
    var_253 = wp::extract(var_24, var_182);
    var_255 = wp::add(var_245, var_254);
    var_256 = wp::extract(var_21, var_255);
    var_257 = wp::mul(var_253, var_256);
    var_259 = wp::add(var_182, var_258);
    var_260 = wp::extract(var_18, var_259);
    var_261 = wp::extract(var_27, var_245);
    var_262 = wp::mul(var_260, var_261);
    var_263 = wp::vec_t<2, wp::float32>(var_257, var_262);
    var_264 = &((var_grid).inv_dx);
    var_266 = wp::load(var_264);
    var_265 = wp::mul(var_263, var_266);
    // xi = wp.vec2(float(bx + a - grid.pad), float(by + b - grid.pad)) * grid.dx             <L 223>
    var_267 = wp::add(var_30, var_182);
    var_268 = &((var_grid).pad);
    var_270 = wp::load(var_268);
    var_269 = wp::sub(var_267, var_270);
    var_271 = wp::float(var_269);
    var_272 = wp::add(var_33, var_245);
    var_273 = &((var_grid).pad);
    var_275 = wp::load(var_273);
    var_274 = wp::sub(var_272, var_275);
    var_276 = wp::float(var_274);
    var_277 = wp::vec_t<2, wp::float32>(var_271, var_276);
    var_278 = &((var_grid).dx);
    var_280 = wp::load(var_278);
    var_279 = wp::mul(var_277, var_280);
    // idx = node_index(s, bx + a, by + b, grid)                                              <L 224>
    var_281 = wp::add(var_30, var_182);
    var_282 = wp::add(var_33, var_245);
    var_283 = node_index_0(var_6, var_281, var_282, var_grid);
    // wp.atomic_add(grid_m, idx, w * mp)                                                     <L 225>
    var_284 = wp::mul(var_252, var_52);
    // var_285 = wp::atomic_add(var_grid_m, var_283, var_284);
    // wp.atomic_add(grid_mv, idx, w * mp * (v[p] + affine[p] * (xi - x[p])))                 <L 226>
    var_286 = wp::mul(var_252, var_52);
    var_287 = wp::address(var_v, var_0);
    var_288 = wp::address(var_affine, var_0);
    var_289 = wp::address(var_x, var_0);
    var_291 = wp::load(var_289);
    var_290 = wp::sub(var_279, var_291);
    var_293 = wp::load(var_288);
    var_292 = wp::mul(var_293, var_290);
    var_295 = wp::load(var_287);
    var_294 = wp::add(var_295, var_292);
    var_296 = wp::mul(var_286, var_294);
    // var_297 = wp::atomic_add(var_grid_mv, var_283, var_296);
    // if with_force == 1:                                                                    <L 227>
    var_299 = (var_with_force == var_298);
    if (var_299) {
        // wp.atomic_add(grid_f, idx, -vol * (sig * grad) + w * mp * g)                       <L 228>
        var_300 = wp::neg(var_55);
        var_301 = wp::mul(var_50, var_265);
        var_302 = wp::mul(var_300, var_301);
        var_303 = wp::mul(var_252, var_52);
        var_304 = wp::mul(var_303, var_10);
        var_305 = wp::add(var_302, var_304);
        // var_306 = wp::atomic_add(var_grid_f, var_283, var_305);
    }
    //---------
    // reverse
    if (var_299) {
        wp::adj_atomic_add(var_grid_f, var_283, var_305, adj_grid_f, adj_283, adj_305, adj_306);
        wp::adj_add(var_302, var_304, adj_302, adj_304, adj_305);
        wp::adj_mul(var_303, var_10, adj_303, adj_10, adj_304);
        wp::adj_mul(var_252, var_52, adj_252, adj_52, adj_303);
        wp::adj_mul(var_300, var_301, adj_300, adj_301, adj_302);
        wp::adj_mul(var_50, var_265, adj_50, adj_265, adj_301);
        wp::adj_neg(var_55, adj_55, adj_300);
        // adj: wp.atomic_add(grid_f, idx, -vol * (sig * grad) + w * mp * g)                  <L 228>
    }
    // adj: if with_force == 1:                                                               <L 227>
    wp::adj_atomic_add(var_grid_mv, var_283, var_296, adj_grid_mv, adj_283, adj_296, adj_297);
    wp::adj_mul(var_286, var_294, adj_286, adj_294, adj_296);
    wp::adj_add(var_295, var_292, adj_287, adj_292, adj_294);
    wp::adj_mul(var_293, var_290, adj_288, adj_290, adj_292);
    wp::adj_sub(var_279, var_291, adj_279, adj_289, adj_290);
    wp::adj_address(var_x, var_0, adj_x, adj_0, adj_289);
    wp::adj_address(var_affine, var_0, adj_affine, adj_0, adj_288);
    wp::adj_address(var_v, var_0, adj_v, adj_0, adj_287);
    wp::adj_mul(var_252, var_52, adj_252, adj_52, adj_286);
    // adj: wp.atomic_add(grid_mv, idx, w * mp * (v[p] + affine[p] * (xi - x[p])))            <L 226>
    wp::adj_atomic_add(var_grid_m, var_283, var_284, adj_grid_m, adj_283, adj_284, adj_285);
    wp::adj_mul(var_252, var_52, adj_252, adj_52, adj_284);
    // adj: wp.atomic_add(grid_m, idx, w * mp)                                                <L 225>
    adj_node_index_0(var_6, var_281, var_282, var_grid, adj_6, adj_281, adj_282, adj_grid, adj_283);
    wp::adj_add(var_33, var_245, adj_33, adj_245, adj_282);
    wp::adj_add(var_30, var_182, adj_30, adj_182, adj_281);
    // adj: idx = node_index(s, bx + a, by + b, grid)                                         <L 224>
    wp::adj_mul(var_277, var_280, adj_277, adj_278, adj_279);
    adj_grid.dx += adj_278;
    wp::adj_vec_t(var_271, var_276, adj_271, adj_276, adj_277);
    wp::adj_float(var_274, adj_274, adj_276);
    wp::adj_sub(var_272, var_275, adj_272, adj_273, adj_274);
    adj_grid.pad = adj_273;
    wp::adj_add(var_33, var_245, adj_33, adj_245, adj_272);
    wp::adj_float(var_269, adj_269, adj_271);
    wp::adj_sub(var_267, var_270, adj_267, adj_268, adj_269);
    adj_grid.pad = adj_268;
    wp::adj_add(var_30, var_182, adj_30, adj_182, adj_267);
    // adj: xi = wp.vec2(float(bx + a - grid.pad), float(by + b - grid.pad)) * grid.dx        <L 223>
    wp::adj_mul(var_263, var_266, adj_263, adj_264, adj_265);
    adj_grid.inv_dx += adj_264;
    wp::adj_vec_t(var_257, var_262, adj_257, adj_262, adj_263);
    wp::adj_mul(var_260, var_261, adj_260, adj_261, adj_262);
    wp::adj_extract(var_27, var_245, adj_27, adj_245, adj_261);
    wp::adj_extract(var_18, var_259, adj_18, adj_259, adj_260);
    wp::adj_add(var_182, var_258, adj_182, adj_258, adj_259);
    wp::adj_mul(var_253, var_256, adj_253, adj_256, adj_257);
    wp::adj_extract(var_21, var_255, adj_21, adj_255, adj_256);
    wp::adj_add(var_245, var_254, adj_245, adj_254, adj_255);
    wp::adj_extract(var_24, var_182, adj_24, adj_182, adj_253);
    // adj: grad = wp.vec2(gx[a] * wy[b + 1], wx[a + 1] * gy[b]) * grid.inv_dx                <L 222>
    wp::adj_mul(var_248, var_251, adj_248, adj_251, adj_252);
    wp::adj_extract(var_21, var_250, adj_21, adj_250, adj_251);
    wp::adj_add(var_245, var_249, adj_245, adj_249, adj_250);
    wp::adj_extract(var_18, var_247, adj_18, adj_247, adj_248);
    wp::adj_add(var_182, var_246, adj_182, adj_246, adj_247);
    // adj: w = wx[a + 1] * wy[b + 1]                                                         <L 221>
    if (var_237) {
        wp::adj_atomic_add(var_grid_f, var_221, var_243, adj_grid_f, adj_221, adj_243, adj_244);
        wp::adj_add(var_240, var_242, adj_240, adj_242, adj_243);
        wp::adj_mul(var_241, var_10, adj_241, adj_10, adj_242);
        wp::adj_mul(var_190, var_52, adj_190, adj_52, adj_241);
        wp::adj_mul(var_238, var_239, adj_238, adj_239, adj_240);
        wp::adj_mul(var_50, var_203, adj_50, adj_203, adj_239);
        wp::adj_neg(var_55, adj_55, adj_238);
        // adj: wp.atomic_add(grid_f, idx, -vol * (sig * grad) + w * mp * g)                  <L 228>
    }
    // adj: if with_force == 1:                                                               <L 227>
    wp::adj_atomic_add(var_grid_mv, var_221, var_234, adj_grid_mv, adj_221, adj_234, adj_235);
    wp::adj_mul(var_224, var_232, adj_224, adj_232, adj_234);
    wp::adj_add(var_233, var_230, adj_225, adj_230, adj_232);
    wp::adj_mul(var_231, var_228, adj_226, adj_228, adj_230);
    wp::adj_sub(var_217, var_229, adj_217, adj_227, adj_228);
    wp::adj_address(var_x, var_0, adj_x, adj_0, adj_227);
    wp::adj_address(var_affine, var_0, adj_affine, adj_0, adj_226);
    wp::adj_address(var_v, var_0, adj_v, adj_0, adj_225);
    wp::adj_mul(var_190, var_52, adj_190, adj_52, adj_224);
    // adj: wp.atomic_add(grid_mv, idx, w * mp * (v[p] + affine[p] * (xi - x[p])))            <L 226>
    wp::adj_atomic_add(var_grid_m, var_221, var_222, adj_grid_m, adj_221, adj_222, adj_223);
    wp::adj_mul(var_190, var_52, adj_190, adj_52, adj_222);
    // adj: wp.atomic_add(grid_m, idx, w * mp)                                                <L 225>
    adj_node_index_0(var_6, var_219, var_220, var_grid, adj_6, adj_219, adj_220, adj_grid, adj_221);
    wp::adj_add(var_33, var_183, adj_33, adj_183, adj_220);
    wp::adj_add(var_30, var_182, adj_30, adj_182, adj_219);
    // adj: idx = node_index(s, bx + a, by + b, grid)                                         <L 224>
    wp::adj_mul(var_215, var_218, adj_215, adj_216, adj_217);
    adj_grid.dx += adj_216;
    wp::adj_vec_t(var_209, var_214, adj_209, adj_214, adj_215);
    wp::adj_float(var_212, adj_212, adj_214);
    wp::adj_sub(var_210, var_213, adj_210, adj_211, adj_212);
    adj_grid.pad = adj_211;
    wp::adj_add(var_33, var_183, adj_33, adj_183, adj_210);
    wp::adj_float(var_207, adj_207, adj_209);
    wp::adj_sub(var_205, var_208, adj_205, adj_206, adj_207);
    adj_grid.pad = adj_206;
    wp::adj_add(var_30, var_182, adj_30, adj_182, adj_205);
    // adj: xi = wp.vec2(float(bx + a - grid.pad), float(by + b - grid.pad)) * grid.dx        <L 223>
    wp::adj_mul(var_201, var_204, adj_201, adj_202, adj_203);
    adj_grid.inv_dx += adj_202;
    wp::adj_vec_t(var_195, var_200, adj_195, adj_200, adj_201);
    wp::adj_mul(var_198, var_199, adj_198, adj_199, adj_200);
    wp::adj_extract(var_27, var_183, adj_27, adj_183, adj_199);
    wp::adj_extract(var_18, var_197, adj_18, adj_197, adj_198);
    wp::adj_add(var_182, var_196, adj_182, adj_196, adj_197);
    wp::adj_mul(var_191, var_194, adj_191, adj_194, adj_195);
    wp::adj_extract(var_21, var_193, adj_21, adj_193, adj_194);
    wp::adj_add(var_183, var_192, adj_183, adj_192, adj_193);
    wp::adj_extract(var_24, var_182, adj_24, adj_182, adj_191);
    // adj: grad = wp.vec2(gx[a] * wy[b + 1], wx[a + 1] * gy[b]) * grid.inv_dx                <L 222>
    wp::adj_mul(var_186, var_189, adj_186, adj_189, adj_190);
    wp::adj_extract(var_21, var_188, adj_21, adj_188, adj_189);
    wp::adj_add(var_183, var_187, adj_183, adj_187, adj_188);
    wp::adj_extract(var_18, var_185, adj_18, adj_185, adj_186);
    wp::adj_add(var_182, var_184, adj_182, adj_184, adj_185);
    // adj: w = wx[a + 1] * wy[b + 1]                                                         <L 221>
    // adj: for b in range(SUPPORT):                                                          <L 220>
    if (var_174) {
        wp::adj_atomic_add(var_grid_f, var_158, var_180, adj_grid_f, adj_158, adj_180, adj_181);
        wp::adj_add(var_177, var_179, adj_177, adj_179, adj_180);
        wp::adj_mul(var_178, var_10, adj_178, adj_10, adj_179);
        wp::adj_mul(var_127, var_52, adj_127, adj_52, adj_178);
        wp::adj_mul(var_175, var_176, adj_175, adj_176, adj_177);
        wp::adj_mul(var_50, var_140, adj_50, adj_140, adj_176);
        wp::adj_neg(var_55, adj_55, adj_175);
        // adj: wp.atomic_add(grid_f, idx, -vol * (sig * grad) + w * mp * g)                  <L 228>
    }
    // adj: if with_force == 1:                                                               <L 227>
    wp::adj_atomic_add(var_grid_mv, var_158, var_171, adj_grid_mv, adj_158, adj_171, adj_172);
    wp::adj_mul(var_161, var_169, adj_161, adj_169, adj_171);
    wp::adj_add(var_170, var_167, adj_162, adj_167, adj_169);
    wp::adj_mul(var_168, var_165, adj_163, adj_165, adj_167);
    wp::adj_sub(var_154, var_166, adj_154, adj_164, adj_165);
    wp::adj_address(var_x, var_0, adj_x, adj_0, adj_164);
    wp::adj_address(var_affine, var_0, adj_affine, adj_0, adj_163);
    wp::adj_address(var_v, var_0, adj_v, adj_0, adj_162);
    wp::adj_mul(var_127, var_52, adj_127, adj_52, adj_161);
    // adj: wp.atomic_add(grid_mv, idx, w * mp * (v[p] + affine[p] * (xi - x[p])))            <L 226>
    wp::adj_atomic_add(var_grid_m, var_158, var_159, adj_grid_m, adj_158, adj_159, adj_160);
    wp::adj_mul(var_127, var_52, adj_127, adj_52, adj_159);
    // adj: wp.atomic_add(grid_m, idx, w * mp)                                                <L 225>
    adj_node_index_0(var_6, var_156, var_157, var_grid, adj_6, adj_156, adj_157, adj_grid, adj_158);
    wp::adj_add(var_33, var_120, adj_33, adj_120, adj_157);
    wp::adj_add(var_30, var_57, adj_30, adj_57, adj_156);
    // adj: idx = node_index(s, bx + a, by + b, grid)                                         <L 224>
    wp::adj_mul(var_152, var_155, adj_152, adj_153, adj_154);
    adj_grid.dx += adj_153;
    wp::adj_vec_t(var_146, var_151, adj_146, adj_151, adj_152);
    wp::adj_float(var_149, adj_149, adj_151);
    wp::adj_sub(var_147, var_150, adj_147, adj_148, adj_149);
    adj_grid.pad = adj_148;
    wp::adj_add(var_33, var_120, adj_33, adj_120, adj_147);
    wp::adj_float(var_144, adj_144, adj_146);
    wp::adj_sub(var_142, var_145, adj_142, adj_143, adj_144);
    adj_grid.pad = adj_143;
    wp::adj_add(var_30, var_57, adj_30, adj_57, adj_142);
    // adj: xi = wp.vec2(float(bx + a - grid.pad), float(by + b - grid.pad)) * grid.dx        <L 223>
    wp::adj_mul(var_138, var_141, adj_138, adj_139, adj_140);
    adj_grid.inv_dx += adj_139;
    wp::adj_vec_t(var_132, var_137, adj_132, adj_137, adj_138);
    wp::adj_mul(var_135, var_136, adj_135, adj_136, adj_137);
    wp::adj_extract(var_27, var_120, adj_27, adj_120, adj_136);
    wp::adj_extract(var_18, var_134, adj_18, adj_134, adj_135);
    wp::adj_add(var_57, var_133, adj_57, adj_133, adj_134);
    wp::adj_mul(var_128, var_131, adj_128, adj_131, adj_132);
    wp::adj_extract(var_21, var_130, adj_21, adj_130, adj_131);
    wp::adj_add(var_120, var_129, adj_120, adj_129, adj_130);
    wp::adj_extract(var_24, var_57, adj_24, adj_57, adj_128);
    // adj: grad = wp.vec2(gx[a] * wy[b + 1], wx[a + 1] * gy[b]) * grid.inv_dx                <L 222>
    wp::adj_mul(var_123, var_126, adj_123, adj_126, adj_127);
    wp::adj_extract(var_21, var_125, adj_21, adj_125, adj_126);
    wp::adj_add(var_120, var_124, adj_120, adj_124, adj_125);
    wp::adj_extract(var_18, var_122, adj_18, adj_122, adj_123);
    wp::adj_add(var_57, var_121, adj_57, adj_121, adj_122);
    // adj: w = wx[a + 1] * wy[b + 1]                                                         <L 221>
    if (var_112) {
        wp::adj_atomic_add(var_grid_f, var_96, var_118, adj_grid_f, adj_96, adj_118, adj_119);
        wp::adj_add(var_115, var_117, adj_115, adj_117, adj_118);
        wp::adj_mul(var_116, var_10, adj_116, adj_10, adj_117);
        wp::adj_mul(var_65, var_52, adj_65, adj_52, adj_116);
        wp::adj_mul(var_113, var_114, adj_113, adj_114, adj_115);
        wp::adj_mul(var_50, var_78, adj_50, adj_78, adj_114);
        wp::adj_neg(var_55, adj_55, adj_113);
        // adj: wp.atomic_add(grid_f, idx, -vol * (sig * grad) + w * mp * g)                  <L 228>
    }
    // adj: if with_force == 1:                                                               <L 227>
    wp::adj_atomic_add(var_grid_mv, var_96, var_109, adj_grid_mv, adj_96, adj_109, adj_110);
    wp::adj_mul(var_99, var_107, adj_99, adj_107, adj_109);
    wp::adj_add(var_108, var_105, adj_100, adj_105, adj_107);
    wp::adj_mul(var_106, var_103, adj_101, adj_103, adj_105);
    wp::adj_sub(var_92, var_104, adj_92, adj_102, adj_103);
    wp::adj_address(var_x, var_0, adj_x, adj_0, adj_102);
    wp::adj_address(var_affine, var_0, adj_affine, adj_0, adj_101);
    wp::adj_address(var_v, var_0, adj_v, adj_0, adj_100);
    wp::adj_mul(var_65, var_52, adj_65, adj_52, adj_99);
    // adj: wp.atomic_add(grid_mv, idx, w * mp * (v[p] + affine[p] * (xi - x[p])))            <L 226>
    wp::adj_atomic_add(var_grid_m, var_96, var_97, adj_grid_m, adj_96, adj_97, adj_98);
    wp::adj_mul(var_65, var_52, adj_65, adj_52, adj_97);
    // adj: wp.atomic_add(grid_m, idx, w * mp)                                                <L 225>
    adj_node_index_0(var_6, var_94, var_95, var_grid, adj_6, adj_94, adj_95, adj_grid, adj_96);
    wp::adj_add(var_33, var_58, adj_33, adj_58, adj_95);
    wp::adj_add(var_30, var_57, adj_30, adj_57, adj_94);
    // adj: idx = node_index(s, bx + a, by + b, grid)                                         <L 224>
    wp::adj_mul(var_90, var_93, adj_90, adj_91, adj_92);
    adj_grid.dx += adj_91;
    wp::adj_vec_t(var_84, var_89, adj_84, adj_89, adj_90);
    wp::adj_float(var_87, adj_87, adj_89);
    wp::adj_sub(var_85, var_88, adj_85, adj_86, adj_87);
    adj_grid.pad = adj_86;
    wp::adj_add(var_33, var_58, adj_33, adj_58, adj_85);
    wp::adj_float(var_82, adj_82, adj_84);
    wp::adj_sub(var_80, var_83, adj_80, adj_81, adj_82);
    adj_grid.pad = adj_81;
    wp::adj_add(var_30, var_57, adj_30, adj_57, adj_80);
    // adj: xi = wp.vec2(float(bx + a - grid.pad), float(by + b - grid.pad)) * grid.dx        <L 223>
    wp::adj_mul(var_76, var_79, adj_76, adj_77, adj_78);
    adj_grid.inv_dx += adj_77;
    wp::adj_vec_t(var_70, var_75, adj_70, adj_75, adj_76);
    wp::adj_mul(var_73, var_74, adj_73, adj_74, adj_75);
    wp::adj_extract(var_27, var_58, adj_27, adj_58, adj_74);
    wp::adj_extract(var_18, var_72, adj_18, adj_72, adj_73);
    wp::adj_add(var_57, var_71, adj_57, adj_71, adj_72);
    wp::adj_mul(var_66, var_69, adj_66, adj_69, adj_70);
    wp::adj_extract(var_21, var_68, adj_21, adj_68, adj_69);
    wp::adj_add(var_58, var_67, adj_58, adj_67, adj_68);
    wp::adj_extract(var_24, var_57, adj_24, adj_57, adj_66);
    // adj: grad = wp.vec2(gx[a] * wy[b + 1], wx[a + 1] * gy[b]) * grid.inv_dx                <L 222>
    wp::adj_mul(var_61, var_64, adj_61, adj_64, adj_65);
    wp::adj_extract(var_21, var_63, adj_21, adj_63, adj_64);
    wp::adj_add(var_58, var_62, adj_58, adj_62, adj_63);
    wp::adj_extract(var_18, var_60, adj_18, adj_60, adj_61);
    wp::adj_add(var_57, var_59, adj_57, adj_59, adj_60);
    // adj: w = wx[a + 1] * wy[b + 1]                                                         <L 221>
    // adj: for b in range(SUPPORT):                                                          <L 220>
    // adj: for a in range(SUPPORT):                                                          <L 219>
    wp::adj_copy(var_56, adj_54, adj_55);
    wp::adj_address(var_volume, var_0, adj_volume, adj_0, adj_54);
    // adj: vol = volume[p]                                                                   <L 218>
    wp::adj_copy(var_53, adj_51, adj_52);
    wp::adj_address(var_mass, var_0, adj_mass, adj_0, adj_51);
    // adj: mp = mass[p]                                                                      <L 217>
    wp::adj_mat_t(var_36, var_40, var_44, var_48, adj_36, adj_40, adj_44, adj_48, adj_50);
    wp::adj_extract(var_49, var_47, adj_46, adj_47, adj_48);
    wp::adj_address(var_stress, var_0, adj_stress, adj_0, adj_46);
    wp::adj_extract(var_45, var_43, adj_42, adj_43, adj_44);
    wp::adj_address(var_stress, var_0, adj_stress, adj_0, adj_42);
    wp::adj_extract(var_41, var_39, adj_38, adj_39, adj_40);
    wp::adj_address(var_stress, var_0, adj_stress, adj_0, adj_38);
    wp::adj_extract(var_37, var_35, adj_34, adj_35, adj_36);
    wp::adj_address(var_stress, var_0, adj_stress, adj_0, adj_34);
    // adj: sig = wp.mat22(stress[p][0], stress[p][2], stress[p][2], stress[p][1])            <L 216>
    wp::adj_extract(var_21, var_31, adj_21, adj_31, adj_32);
    // adj: by = int(wy[0])                                                                   <L 215>
    wp::adj_extract(var_18, var_28, adj_18, adj_28, adj_29);
    // adj: bx = int(wx[0])                                                                   <L 214>
    adj_shape_grads_0(var_26, var_17, adj_26, adj_17, adj_27);
    wp::adj_extract(var_13, var_25, adj_13, adj_25, adj_26);
    // adj: gy = shape_grads(fx[1], SHAPE)                                                    <L 213>
    adj_shape_grads_0(var_23, var_17, adj_23, adj_17, adj_24);
    wp::adj_extract(var_13, var_22, adj_13, adj_22, adj_23);
    // adj: gx = shape_grads(fx[0], SHAPE)                                                    <L 212>
    adj_shape_weights_0(var_20, var_17, adj_20, adj_17, adj_21);
    wp::adj_extract(var_13, var_19, adj_13, adj_19, adj_20);
    // adj: wy = shape_weights(fx[1], SHAPE)                                                  <L 211>
    adj_shape_weights_0(var_16, var_17, adj_16, adj_17, adj_18);
    wp::adj_extract(var_13, var_15, adj_13, adj_15, adj_16);
    // adj: wx = shape_weights(fx[0], SHAPE)                                                  <L 210>
    adj_grid_coord_0(var_14, var_grid, adj_12, adj_grid, adj_13);
    wp::adj_address(var_x, var_0, adj_x, adj_0, adj_12);
    // adj: fx = grid_coord(x[p], grid)                                                       <L 209>
    wp::adj_mul(var_11, var_gravity_scale, adj_9, adj_gravity_scale, adj_10);
    adj_8.gravity += adj_9;
    wp::adj_address(var_scenes, var_6, adj_scenes, adj_6, adj_8);
    // adj: g = scenes[s].gravity * gravity_scale                                             <L 208>
    wp::adj_copy(var_7, adj_5, adj_6);
    wp::adj_address(var_scene_of, var_0, adj_scene_of, adj_0, adj_5);
    // adj: s = scene_of[p]                                                                   <L 207>
    if (var_4) {
        label0:;
        // adj: return                                                                        <L 206>
    }
    adj_within_grid_0(var_3, var_grid, adj_1, adj_grid, adj_2);
    wp::adj_address(var_x, var_0, adj_x, adj_0, adj_1);
    // adj: if not within_grid(x[p], grid):                                                   <L 205>
    // adj: p = wp.tid()                                                                      <L 204>
    // adj: def p2g(                                                                          <L 187>
    return;
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void particle_kernels__locals__p2g_e6f74b0e_cpu_forward_tasks(
    wp::launch_bounds_t<1> *dim,
    wp_args_particle_kernels__locals__p2g_e6f74b0e *_wp_args)
{
    for (size_t task_index = 0; task_index < dim->size; ++task_index)
    {
        particle_kernels__locals__p2g_e6f74b0e_cpu_kernel_forward<wp_linear_contiguous>(*dim, task_index, _wp_args);
    }
}

static WP_FORCEINLINE void particle_kernels__locals__p2g_e6f74b0e_cpu_forward_dispatch(
    wp::launch_bounds_t<1> *dim,
    wp_args_particle_kernels__locals__p2g_e6f74b0e *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    const bool wp_linear_contiguous = dim->coord_mult == 1 && ((_wp_args->scenes.strides[0] == (int)sizeof(SceneParams_cc0d9e86)) & (_wp_args->scene_of.strides[0] == (int)sizeof(wp::int32)) & (_wp_args->x.strides[0] == (int)sizeof(wp::vec_t<2, wp::float32>)) & (_wp_args->v.strides[0] == (int)sizeof(wp::vec_t<2, wp::float32>)) & (_wp_args->affine.strides[0] == (int)sizeof(wp::mat_t<2, 2, wp::float32>)) & (_wp_args->stress.strides[0] == (int)sizeof(wp::vec_t<4, wp::float32>)) & (_wp_args->volume.strides[0] == (int)sizeof(wp::float32)) & (_wp_args->mass.strides[0] == (int)sizeof(wp::float32)) & (_wp_args->grid_m.strides[0] == (int)sizeof(wp::float32)) & (_wp_args->grid_mv.strides[0] == (int)sizeof(wp::vec_t<2, wp::float32>)) & (_wp_args->grid_f.strides[0] == (int)sizeof(wp::vec_t<2, wp::float32>)));
    if (wp_linear_contiguous)
        particle_kernels__locals__p2g_e6f74b0e_cpu_forward_tasks<true>(dim, _wp_args);
    else
        particle_kernels__locals__p2g_e6f74b0e_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void particle_kernels__locals__p2g_e6f74b0e_cpu_forward(
    wp::launch_bounds_t<1> *dim,
    wp_args_particle_kernels__locals__p2g_e6f74b0e *_wp_args)
{
    particle_kernels__locals__p2g_e6f74b0e_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void particle_kernels__locals__p2g_e6f74b0e_cpu_backward_tasks(
    wp::launch_bounds_t<1> *dim,
    wp_args_particle_kernels__locals__p2g_e6f74b0e *_wp_args,
    wp_args_particle_kernels__locals__p2g_e6f74b0e *_wp_adj_args)
{
    for (size_t task_index = 0; task_index < dim->size; ++task_index)
    {
        particle_kernels__locals__p2g_e6f74b0e_cpu_kernel_backward<wp_linear_contiguous>(
            *dim, task_index, _wp_args, _wp_adj_args);
    }
}

static WP_FORCEINLINE void particle_kernels__locals__p2g_e6f74b0e_cpu_backward_dispatch(
    wp::launch_bounds_t<1> *dim,
    wp_args_particle_kernels__locals__p2g_e6f74b0e *_wp_args,
    wp_args_particle_kernels__locals__p2g_e6f74b0e *_wp_adj_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    const bool wp_linear_contiguous = dim->coord_mult == 1 && ((_wp_args->scenes.strides[0] == (int)sizeof(SceneParams_cc0d9e86)) & (_wp_adj_args->scenes.strides[0] == (int)sizeof(SceneParams_cc0d9e86)) & (_wp_args->scene_of.strides[0] == (int)sizeof(wp::int32)) & (_wp_adj_args->scene_of.strides[0] == (int)sizeof(wp::int32)) & (_wp_args->x.strides[0] == (int)sizeof(wp::vec_t<2, wp::float32>)) & (_wp_adj_args->x.strides[0] == (int)sizeof(wp::vec_t<2, wp::float32>)) & (_wp_args->v.strides[0] == (int)sizeof(wp::vec_t<2, wp::float32>)) & (_wp_adj_args->v.strides[0] == (int)sizeof(wp::vec_t<2, wp::float32>)) & (_wp_args->affine.strides[0] == (int)sizeof(wp::mat_t<2, 2, wp::float32>)) & (_wp_adj_args->affine.strides[0] == (int)sizeof(wp::mat_t<2, 2, wp::float32>)) & (_wp_args->stress.strides[0] == (int)sizeof(wp::vec_t<4, wp::float32>)) & (_wp_adj_args->stress.strides[0] == (int)sizeof(wp::vec_t<4, wp::float32>)) & (_wp_args->volume.strides[0] == (int)sizeof(wp::float32)) & (_wp_adj_args->volume.strides[0] == (int)sizeof(wp::float32)) & (_wp_args->mass.strides[0] == (int)sizeof(wp::float32)) & (_wp_adj_args->mass.strides[0] == (int)sizeof(wp::float32)) & (_wp_args->grid_m.strides[0] == (int)sizeof(wp::float32)) & (_wp_adj_args->grid_m.strides[0] == (int)sizeof(wp::float32)) & (_wp_args->grid_mv.strides[0] == (int)sizeof(wp::vec_t<2, wp::float32>)) & (_wp_adj_args->grid_mv.strides[0] == (int)sizeof(wp::vec_t<2, wp::float32>)) & (_wp_args->grid_f.strides[0] == (int)sizeof(wp::vec_t<2, wp::float32>)) & (_wp_adj_args->grid_f.strides[0] == (int)sizeof(wp::vec_t<2, wp::float32>)));
    if (wp_linear_contiguous)
        particle_kernels__locals__p2g_e6f74b0e_cpu_backward_tasks<true>(dim, _wp_args, _wp_adj_args);
    else
        particle_kernels__locals__p2g_e6f74b0e_cpu_backward_tasks<false>(dim, _wp_args, _wp_adj_args);
}

extern "C" {

WP_API void particle_kernels__locals__p2g_e6f74b0e_cpu_backward(
    wp::launch_bounds_t<1> *dim,
    wp_args_particle_kernels__locals__p2g_e6f74b0e *_wp_args,
    wp_args_particle_kernels__locals__p2g_e6f74b0e *_wp_adj_args)
{
    particle_kernels__locals__p2g_e6f74b0e_cpu_backward_dispatch(dim, _wp_args, _wp_adj_args);
}

} // extern C

