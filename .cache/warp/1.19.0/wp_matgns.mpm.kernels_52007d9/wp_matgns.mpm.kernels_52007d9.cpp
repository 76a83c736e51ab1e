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


struct GridSpec_51e05df9
{
    wp::float32 dx;
    wp::float32 inv_dx;
    wp::int32 nx;
    wp::int32 ny;
    wp::int32 pad;
    wp::float32 length_x;
    wp::float32 length_y;
    wp::int32 shape;
    wp::float32 mass_threshold;


    GridSpec_51e05df9() = default;
    CUDA_CALLABLE GridSpec_51e05df9(wp::float32 const& dx,
    wp::float32 const& inv_dx = {},
    wp::int32 const& nx = {},
    wp::int32 const& ny = {},
    wp::int32 const& pad = {},
    wp::float32 const& length_x = {},
    wp::float32 const& length_y = {},
    wp::int32 const& shape = {},
    wp::float32 const& mass_threshold = {})
        : dx{dx}
        , inv_dx{inv_dx}
        , nx{nx}
        , ny{ny}
        , pad{pad}
        , length_x{length_x}
        , length_y{length_y}
        , shape{shape}
        , mass_threshold{mass_threshold}

    {
    }

    CUDA_CALLABLE GridSpec_51e05df9& operator += (const GridSpec_51e05df9& rhs)
    {    dx += rhs.dx;
    inv_dx += rhs.inv_dx;
    nx += rhs.nx;
    ny += rhs.ny;
    pad += rhs.pad;
    length_x += rhs.length_x;
    length_y += rhs.length_y;
    shape += rhs.shape;
    mass_threshold += rhs.mass_threshold;

        return *this;}

};

static CUDA_CALLABLE void adj_GridSpec_51e05df9(wp::float32 const&,
    wp::float32 const&,
    wp::int32 const&,
    wp::int32 const&,
    wp::int32 const&,
    wp::float32 const&,
    wp::float32 const&,
    wp::int32 const&,
    wp::float32 const&,
    wp::float32 & adj_dx,
    wp::float32 & adj_inv_dx,
    wp::int32 & adj_nx,
    wp::int32 & adj_ny,
    wp::int32 & adj_pad,
    wp::float32 & adj_length_x,
    wp::float32 & adj_length_y,
    wp::int32 & adj_shape,
    wp::float32 & adj_mass_threshold,
    GridSpec_51e05df9 & adj_ret)
{
    adj_dx += adj_ret.dx;
    adj_inv_dx += adj_ret.inv_dx;
    adj_nx += adj_ret.nx;
    adj_ny += adj_ret.ny;
    adj_pad += adj_ret.pad;
    adj_length_x += adj_ret.length_x;
    adj_length_y += adj_ret.length_y;
    adj_shape += adj_ret.shape;
    adj_mass_threshold += adj_ret.mass_threshold;
}

// Required when compiling adjoints.
CUDA_CALLABLE GridSpec_51e05df9 add(const GridSpec_51e05df9& a, const GridSpec_51e05df9& b)
{
    return GridSpec_51e05df9();
}

CUDA_CALLABLE void adj_atomic_add(GridSpec_51e05df9* p, GridSpec_51e05df9 t)
{
    wp::adj_atomic_add(&p->dx, t.dx);
    wp::adj_atomic_add(&p->inv_dx, t.inv_dx);
    wp::adj_atomic_add(&p->nx, t.nx);
    wp::adj_atomic_add(&p->ny, t.ny);
    wp::adj_atomic_add(&p->pad, t.pad);
    wp::adj_atomic_add(&p->length_x, t.length_x);
    wp::adj_atomic_add(&p->length_y, t.length_y);
    wp::adj_atomic_add(&p->shape, t.shape);
    wp::adj_atomic_add(&p->mass_threshold, t.mass_threshold);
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




struct ReturnResult_a0f719c4
{
    wp::vec_t<3, wp::float32> stress;
    wp::vec_t<3, wp::float32> dlam;
    wp::int32 active;


    ReturnResult_a0f719c4() = default;
    CUDA_CALLABLE ReturnResult_a0f719c4(wp::vec_t<3, wp::float32> const& stress,
    wp::vec_t<3, wp::float32> const& dlam = {},
    wp::int32 const& active = {})
        : stress{stress}
        , dlam{dlam}
        , active{active}

    {
    }

    CUDA_CALLABLE ReturnResult_a0f719c4& operator += (const ReturnResult_a0f719c4& rhs)
    {    stress += rhs.stress;
    dlam += rhs.dlam;
    active += rhs.active;

        return *this;}

};

static CUDA_CALLABLE void adj_ReturnResult_a0f719c4(wp::vec_t<3, wp::float32> const&,
    wp::vec_t<3, wp::float32> const&,
    wp::int32 const&,
    wp::vec_t<3, wp::float32> & adj_stress,
    wp::vec_t<3, wp::float32> & adj_dlam,
    wp::int32 & adj_active,
    ReturnResult_a0f719c4 & adj_ret)
{
    adj_stress += adj_ret.stress;
    adj_dlam += adj_ret.dlam;
    adj_active += adj_ret.active;
}

// Required when compiling adjoints.
CUDA_CALLABLE ReturnResult_a0f719c4 add(const ReturnResult_a0f719c4& a, const ReturnResult_a0f719c4& b)
{
    return ReturnResult_a0f719c4();
}

CUDA_CALLABLE void adj_atomic_add(ReturnResult_a0f719c4* p, ReturnResult_a0f719c4 t)
{
    wp::adj_atomic_add(&p->stress, t.stress);
    wp::adj_atomic_add(&p->dlam, t.dlam);
    wp::adj_atomic_add(&p->active, t.active);
}




// /work/main/src/matgns/mpm/kernels.py:84
static wp::vec_t<2, wp::float32> grid_coord_0(
    wp::vec_t<2, wp::float32> var_x,
    GridSpec_51e05df9 var_grid)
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
    // def grid_coord(x: wp.vec2, grid: GridSpec) -> wp.vec2:                                 <L 85>
    // return wp.vec2(x[0] * grid.inv_dx + float(grid.pad), x[1] * grid.inv_dx + float(grid.pad))       <L 86>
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


// /work/main/src/matgns/mpm/kernels.py:50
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
    // def shape_weights(fx: float, shape: int) -> wp.vec4:                                   <L 51>
    // if shape == LINEAR:                                                                    <L 53>
    var_1 = (var_shape == var_0);
    if (var_1) {
        // base = wp.floor(fx)                                                                <L 54>
        var_2 = wp::floor(var_fx);
        // fr = fx - base                                                                     <L 55>
        var_3 = wp::sub(var_fx, var_2);
        // return wp.vec4(base, 1.0 - fr, fr, 0.0)                                            <L 56>
        var_5 = wp::sub(var_4, var_3);
        var_7 = wp::vec_t<4, wp::float32>(var_2, var_5, var_3, var_6);
        return var_7;
    }
    // base = wp.floor(fx - 0.5)                                                              <L 57>
    var_9 = wp::sub(var_fx, var_8);
    var_10 = wp::floor(var_9);
    // fr = fx - base                                                                         <L 58>
    var_11 = wp::sub(var_fx, var_10);
    // return wp.vec4(base, 0.5 * (1.5 - fr) * (1.5 - fr), 0.75 - (fr - 1.0) * (fr - 1.0), 0.5 * (fr - 0.5) * (fr - 0.5))       <L 59>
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


// /work/main/src/matgns/mpm/kernels.py:62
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
    // def shape_grads(fx: float, shape: int) -> wp.vec3:                                     <L 63>
    // if shape == LINEAR:                                                                    <L 65>
    var_1 = (var_shape == var_0);
    if (var_1) {
        // return wp.vec3(-1.0, 1.0, 0.0)                                                     <L 66>
        var_5 = wp::vec_t<3, wp::float32>(var_2, var_3, var_4);
        return var_5;
    }
    // base = wp.floor(fx - 0.5)                                                              <L 67>
    var_7 = wp::sub(var_fx, var_6);
    var_8 = wp::floor(var_7);
    // fr = fx - base                                                                         <L 68>
    var_9 = wp::sub(var_fx, var_8);
    // return wp.vec3(fr - 1.5, -2.0 * (fr - 1.0), fr - 0.5)                                  <L 69>
    var_11 = wp::sub(var_9, var_10);
    var_14 = wp::sub(var_9, var_13);
    var_15 = wp::mul(var_12, var_14);
    var_17 = wp::sub(var_9, var_16);
    var_18 = wp::vec_t<3, wp::float32>(var_11, var_15, var_17);
    return var_18;
}


// /work/main/src/matgns/mpm/kernels.py:72
static wp::int32 support_0(
    wp::int32 var_shape)
{
    //---------
    // primal vars
    const wp::int32 var_0 = 0;
    bool var_1;
    const wp::int32 var_2 = 2;
    const wp::int32 var_3 = 3;
    //---------
    // forward
    // def support(shape: int) -> int:                                                        <L 73>
    // if shape == LINEAR:                                                                    <L 74>
    var_1 = (var_shape == var_0);
    if (var_1) {
        // return 2                                                                           <L 75>
        return var_2;
    }
    // return 3                                                                               <L 76>
    return var_3;
}


// /work/main/src/matgns/mpm/kernels.py:79
static wp::int32 node_index_0(
    wp::int32 var_scene,
    wp::int32 var_i,
    wp::int32 var_j,
    GridSpec_51e05df9 var_grid)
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
    // def node_index(scene: int, i: int, j: int, grid: GridSpec) -> int:                     <L 80>
    // return (scene * grid.nx + i) * grid.ny + j                                             <L 81>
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


// /work/main/src/matgns/mpm/kernels.py:196
static wp::mat_t<2, 2, wp::float32> velocity_gradient_0(
    wp::int32 var_p,
    wp::int32 var_s,
    wp::vec_t<2, wp::float32> var_x,
    GridSpec_51e05df9 var_grid,
    wp::array_t<wp::vec_t<2, wp::float32>> var_grid_v)
{
    //---------
    // primal vars
    wp::vec_t<2, wp::float32> var_0;
    const wp::int32 var_1 = 0;
    wp::float32 var_2;
    wp::int32* var_3;
    wp::vec_t<4, wp::float32> var_4;
    wp::int32 var_5;
    const wp::int32 var_6 = 1;
    wp::float32 var_7;
    wp::int32* var_8;
    wp::vec_t<4, wp::float32> var_9;
    wp::int32 var_10;
    const wp::int32 var_11 = 0;
    wp::float32 var_12;
    wp::int32* var_13;
    wp::vec_t<3, wp::float32> var_14;
    wp::int32 var_15;
    const wp::int32 var_16 = 1;
    wp::float32 var_17;
    wp::int32* var_18;
    wp::vec_t<3, wp::float32> var_19;
    wp::int32 var_20;
    const wp::int32 var_21 = 0;
    wp::float32 var_22;
    wp::int32 var_23;
    const wp::int32 var_24 = 0;
    wp::float32 var_25;
    wp::int32 var_26;
    const wp::float32 var_27 = 0.0;
    const wp::float32 var_28 = 0.0;
    const wp::float32 var_29 = 0.0;
    const wp::float32 var_30 = 0.0;
    wp::mat_t<2, 2, wp::float32> var_31;
    wp::int32* var_32;
    wp::int32 var_33;
    wp::int32 var_34;
    wp::range_t var_35;
    wp::int32 var_36;
    wp::range_t var_37;
    wp::int32 var_38;
    wp::float32 var_39;
    const wp::int32 var_40 = 1;
    wp::int32 var_41;
    wp::float32 var_42;
    wp::float32 var_43;
    const wp::int32 var_44 = 1;
    wp::int32 var_45;
    wp::float32 var_46;
    wp::float32 var_47;
    wp::float32 var_48;
    wp::vec_t<2, wp::float32> var_49;
    wp::float32* var_50;
    wp::vec_t<2, wp::float32> var_51;
    wp::float32 var_52;
    wp::int32 var_53;
    wp::int32 var_54;
    wp::int32 var_55;
    wp::vec_t<2, wp::float32>* var_56;
    wp::mat_t<2, 2, wp::float32> var_57;
    wp::vec_t<2, wp::float32> var_58;
    wp::mat_t<2, 2, wp::float32> var_59;
    //---------
    // forward
    // def velocity_gradient(p: int, s: int, x: wp.vec2, grid: GridSpec, grid_v: wp.array(dtype=wp.vec2)) -> wp.mat22:       <L 197>
    // fx = grid_coord(x, grid)                                                               <L 198>
    var_0 = grid_coord_0(var_x, var_grid);
    // wx = shape_weights(fx[0], grid.shape)                                                  <L 199>
    var_2 = wp::extract(var_0, var_1);
    var_3 = &((var_grid).shape);
    var_5 = wp::load(var_3);
    var_4 = shape_weights_0(var_2, var_5);
    // wy = shape_weights(fx[1], grid.shape)                                                  <L 200>
    var_7 = wp::extract(var_0, var_6);
    var_8 = &((var_grid).shape);
    var_10 = wp::load(var_8);
    var_9 = shape_weights_0(var_7, var_10);
    // gx = shape_grads(fx[0], grid.shape)                                                    <L 201>
    var_12 = wp::extract(var_0, var_11);
    var_13 = &((var_grid).shape);
    var_15 = wp::load(var_13);
    var_14 = shape_grads_0(var_12, var_15);
    // gy = shape_grads(fx[1], grid.shape)                                                    <L 202>
    var_17 = wp::extract(var_0, var_16);
    var_18 = &((var_grid).shape);
    var_20 = wp::load(var_18);
    var_19 = shape_grads_0(var_17, var_20);
    // bx = int(wx[0])                                                                        <L 203>
    var_22 = wp::extract(var_4, var_21);
    var_23 = wp::int(var_22);
    // by = int(wy[0])                                                                        <L 204>
    var_25 = wp::extract(var_9, var_24);
    var_26 = wp::int(var_25);
    // vel_grad = wp.mat22(0.0, 0.0, 0.0, 0.0)                                                <L 205>
    var_31 = wp::mat_t<2, 2, wp::float32>(var_27, var_28, var_29, var_30);
    // n = support(grid.shape)                                                                <L 206>
    var_32 = &((var_grid).shape);
    var_34 = wp::load(var_32);
    var_33 = support_0(var_34);
    // for a in range(n):                                                                     <L 207>
    var_35 = wp::range(var_33);
    start_for_0:;
        if (iter_cmp(var_35) == 0) goto end_for_0;
        var_36 = wp::iter_next(var_35);
        // for b in range(n):                                                                 <L 208>
        var_37 = wp::range(var_33);
        start_for_2:;
            if (iter_cmp(var_37) == 0) goto end_for_2;
            var_38 = wp::iter_next(var_37);
            // grad = wp.vec2(gx[a] * wy[b + 1], wx[a + 1] * gy[b]) * grid.inv_dx             <L 209>
            var_39 = wp::extract(var_14, var_36);
            var_41 = wp::add(var_38, var_40);
            var_42 = wp::extract(var_9, var_41);
            var_43 = wp::mul(var_39, var_42);
            var_45 = wp::add(var_36, var_44);
            var_46 = wp::extract(var_4, var_45);
            var_47 = wp::extract(var_19, var_38);
            var_48 = wp::mul(var_46, var_47);
            var_49 = wp::vec_t<2, wp::float32>(var_43, var_48);
            var_50 = &((var_grid).inv_dx);
            var_52 = wp::load(var_50);
            var_51 = wp::mul(var_49, var_52);
            // vel_grad = vel_grad + wp.outer(grid_v[node_index(s, bx + a, by + b, grid)], grad)       <L 210>
            var_53 = wp::add(var_23, var_36);
            var_54 = wp::add(var_26, var_38);
            var_55 = node_index_0(var_s, var_53, var_54, var_grid);
            var_56 = wp::address(var_grid_v, var_55);
            var_58 = wp::load(var_56);
            var_57 = wp::outer(var_58, var_51);
            var_59 = wp::add(var_31, var_57);
            wp::assign(var_31, var_59);
            goto start_for_2;
        end_for_2:;
        goto start_for_0;
    end_for_0:;
    // return vel_grad                                                                        <L 211>
    return var_31;
}


// /work/main/src/matgns/mpm/return_mapping.py:77
static wp::vec_t<3, wp::float32> sort_desc_0(
    wp::vec_t<3, wp::float32> var_s)
{
    //---------
    // primal vars
    const wp::int32 var_0 = 0;
    wp::float32 var_1;
    const wp::int32 var_2 = 1;
    wp::float32 var_3;
    const wp::int32 var_4 = 2;
    wp::float32 var_5;
    bool var_6;
    wp::float32 var_7;
    wp::float32 var_8;
    wp::float32 var_9;
    wp::float32 var_10;
    wp::float32 var_11;
    bool var_12;
    wp::float32 var_13;
    wp::float32 var_14;
    wp::float32 var_15;
    wp::float32 var_16;
    wp::float32 var_17;
    wp::float32 var_18;
    bool var_19;
    wp::float32 var_20;
    wp::float32 var_21;
    wp::float32 var_22;
    wp::float32 var_23;
    wp::float32 var_24;
    wp::float32 var_25;
    wp::vec_t<3, wp::float32> var_26;
    //---------
    // forward
    // def sort_desc(s: wp.vec3) -> wp.vec3:                                                  <L 78>
    // a = s[0]                                                                               <L 79>
    var_1 = wp::extract(var_s, var_0);
    // b = s[1]                                                                               <L 80>
    var_3 = wp::extract(var_s, var_2);
    // c = s[2]                                                                               <L 81>
    var_5 = wp::extract(var_s, var_4);
    // if a < b:                                                                              <L 82>
    var_6 = (var_1 < var_3);
    if (var_6) {
        // tmp = a                                                                            <L 83>
        var_7 = wp::copy(var_1);
        // a = b                                                                              <L 84>
        var_8 = wp::copy(var_3);
        // b = tmp                                                                            <L 85>
        var_9 = wp::copy(var_7);
    }
    var_10 = wp::where(var_6, var_8, var_1);
    var_11 = wp::where(var_6, var_9, var_3);
    // if b < c:                                                                              <L 86>
    var_12 = (var_11 < var_5);
    if (var_12) {
        // tmp = b                                                                            <L 87>
        var_13 = wp::copy(var_11);
        // b = c                                                                              <L 88>
        var_14 = wp::copy(var_5);
        // c = tmp                                                                            <L 89>
        var_15 = wp::copy(var_13);
    }
    var_16 = wp::where(var_12, var_14, var_11);
    var_17 = wp::where(var_12, var_15, var_5);
    var_18 = wp::where(var_12, var_13, var_7);
    // if a < b:                                                                              <L 90>
    var_19 = (var_10 < var_16);
    if (var_19) {
        // tmp = a                                                                            <L 91>
        var_20 = wp::copy(var_10);
        // a = b                                                                              <L 92>
        var_21 = wp::copy(var_16);
        // b = tmp                                                                            <L 93>
        var_22 = wp::copy(var_20);
    }
    var_23 = wp::where(var_19, var_21, var_10);
    var_24 = wp::where(var_19, var_22, var_16);
    var_25 = wp::where(var_19, var_20, var_18);
    // return wp.vec3(a, b, c)                                                                <L 94>
    var_26 = wp::vec_t<3, wp::float32>(var_23, var_24, var_17);
    return var_26;
}


// /work/main/src/matgns/mpm/return_mapping.py:97
static wp::float32 yield_value_0(
    wp::vec_t<3, wp::float32> var_s,
    wp::float32 var_sin_phi,
    wp::float32 var_k_mc,
    wp::float32 var_t)
{
    //---------
    // primal vars
    wp::vec_t<3, wp::float32> var_0;
    const wp::int32 var_1 = 0;
    wp::float32 var_2;
    const wp::int32 var_3 = 2;
    wp::float32 var_4;
    wp::float32 var_5;
    const wp::int32 var_6 = 0;
    wp::float32 var_7;
    const wp::int32 var_8 = 2;
    wp::float32 var_9;
    wp::float32 var_10;
    wp::float32 var_11;
    wp::float32 var_12;
    wp::float32 var_13;
    const wp::int32 var_14 = 0;
    wp::float32 var_15;
    wp::float32 var_16;
    wp::float32 var_17;
    //---------
    // forward
    // def yield_value(s: wp.vec3, sin_phi: float, k_mc: float, t: float) -> float:           <L 98>
    // q = sort_desc(s)                                                                       <L 100>
    var_0 = sort_desc_0(var_s);
    // f_mc = (q[0] - q[2]) + (q[0] + q[2]) * sin_phi - k_mc                                  <L 101>
    var_2 = wp::extract(var_0, var_1);
    var_4 = wp::extract(var_0, var_3);
    var_5 = wp::sub(var_2, var_4);
    var_7 = wp::extract(var_0, var_6);
    var_9 = wp::extract(var_0, var_8);
    var_10 = wp::add(var_7, var_9);
    var_11 = wp::mul(var_10, var_sin_phi);
    var_12 = wp::add(var_5, var_11);
    var_13 = wp::sub(var_12, var_k_mc);
    // f_t = q[0] - t                                                                         <L 102>
    var_15 = wp::extract(var_0, var_14);
    var_16 = wp::sub(var_15, var_t);
    // return wp.max(f_mc, f_t)                                                               <L 103>
    var_17 = wp::max(var_13, var_16);
    return var_17;
}


// /work/main/src/matgns/mpm/return_mapping.py:47
static wp::vec_t<3, wp::float32> plane_normal_0(
    wp::int32 var_i,
    wp::float32 var_s)
{
    //---------
    // primal vars
    const wp::int32 var_0 = 0;
    bool var_1;
    const wp::float32 var_2 = 1.0;
    wp::float32 var_3;
    const wp::float32 var_4 = 0.0;
    const wp::float32 var_5 = 1.0;
    wp::float32 var_6;
    wp::float32 var_7;
    wp::vec_t<3, wp::float32> var_8;
    const wp::int32 var_9 = 1;
    bool var_10;
    const wp::float32 var_11 = 1.0;
    wp::float32 var_12;
    const wp::float32 var_13 = 1.0;
    wp::float32 var_14;
    wp::float32 var_15;
    const wp::float32 var_16 = 0.0;
    wp::vec_t<3, wp::float32> var_17;
    const wp::int32 var_18 = 2;
    bool var_19;
    const wp::float32 var_20 = 0.0;
    const wp::float32 var_21 = 1.0;
    wp::float32 var_22;
    const wp::float32 var_23 = 1.0;
    wp::float32 var_24;
    wp::float32 var_25;
    wp::vec_t<3, wp::float32> var_26;
    const wp::int32 var_27 = 3;
    bool var_28;
    const wp::float32 var_29 = 1.0;
    const wp::float32 var_30 = 0.0;
    const wp::float32 var_31 = 0.0;
    wp::vec_t<3, wp::float32> var_32;
    const wp::int32 var_33 = 4;
    bool var_34;
    const wp::float32 var_35 = 0.0;
    const wp::float32 var_36 = 1.0;
    const wp::float32 var_37 = 0.0;
    wp::vec_t<3, wp::float32> var_38;
    const wp::float32 var_39 = 0.0;
    const wp::float32 var_40 = 0.0;
    const wp::float32 var_41 = 1.0;
    wp::vec_t<3, wp::float32> var_42;
    //---------
    // forward
    // def plane_normal(i: int, s: float) -> wp.vec3:                                         <L 48>
    // if i == 0:                                                                             <L 50>
    var_1 = (var_i == var_0);
    if (var_1) {
        // return wp.vec3(1.0 + s, 0.0, -(1.0 - s))                                           <L 51>
        var_3 = wp::add(var_2, var_s);
        var_6 = wp::sub(var_5, var_s);
        var_7 = wp::neg(var_6);
        var_8 = wp::vec_t<3, wp::float32>(var_3, var_4, var_7);
        return var_8;
    }
    // if i == 1:                                                                             <L 52>
    var_10 = (var_i == var_9);
    if (var_10) {
        // return wp.vec3(1.0 + s, -(1.0 - s), 0.0)                                           <L 53>
        var_12 = wp::add(var_11, var_s);
        var_14 = wp::sub(var_13, var_s);
        var_15 = wp::neg(var_14);
        var_17 = wp::vec_t<3, wp::float32>(var_12, var_15, var_16);
        return var_17;
    }
    // if i == 2:                                                                             <L 54>
    var_19 = (var_i == var_18);
    if (var_19) {
        // return wp.vec3(0.0, 1.0 + s, -(1.0 - s))                                           <L 55>
        var_22 = wp::add(var_21, var_s);
        var_24 = wp::sub(var_23, var_s);
        var_25 = wp::neg(var_24);
        var_26 = wp::vec_t<3, wp::float32>(var_20, var_22, var_25);
        return var_26;
    }
    // if i == 3:                                                                             <L 56>
    var_28 = (var_i == var_27);
    if (var_28) {
        // return wp.vec3(1.0, 0.0, 0.0)                                                      <L 57>
        var_32 = wp::vec_t<3, wp::float32>(var_29, var_30, var_31);
        return var_32;
    }
    // if i == 4:                                                                             <L 58>
    var_34 = (var_i == var_33);
    if (var_34) {
        // return wp.vec3(0.0, 1.0, 0.0)                                                      <L 59>
        var_38 = wp::vec_t<3, wp::float32>(var_35, var_36, var_37);
        return var_38;
    }
    // return wp.vec3(0.0, 0.0, 1.0)                                                          <L 60>
    var_42 = wp::vec_t<3, wp::float32>(var_39, var_40, var_41);
    return var_42;
}


// /work/main/src/matgns/mpm/return_mapping.py:63
static wp::float32 plane_limit_0(
    wp::int32 var_i,
    wp::float32 var_k_mc,
    wp::float32 var_t)
{
    //---------
    // primal vars
    const wp::int32 var_0 = 3;
    bool var_1;
    //---------
    // forward
    // def plane_limit(i: int, k_mc: float, t: float) -> float:                               <L 64>
    // if i < 3:                                                                              <L 65>
    var_1 = (var_i < var_0);
    if (var_1) {
        // return k_mc                                                                        <L 66>
        return var_k_mc;
    }
    // return t                                                                               <L 67>
    return var_t;
}


// /work/main/src/matgns/mpm/return_mapping.py:175
static wp::int32 violated_planes_0(
    wp::vec_t<3, wp::float32> var_s,
    wp::float32 var_sin_phi,
    wp::float32 var_k_mc,
    wp::float32 var_t,
    wp::float32 var_tol)
{
    //---------
    // primal vars
    const wp::int32 var_0 = 0;
    const wp::int32 var_1 = 0;
    wp::vec_t<3, wp::float32> var_2;
    wp::float32 var_3;
    wp::float32 var_4;
    wp::float32 var_5;
    bool var_6;
    const wp::int32 var_7 = 1;
    wp::int32 var_8;
    wp::int32 var_9;
    wp::int32 var_10;
    const wp::int32 var_11 = 1;
    wp::vec_t<3, wp::float32> var_12;
    wp::float32 var_13;
    wp::float32 var_14;
    wp::float32 var_15;
    bool var_16;
    const wp::int32 var_17 = 1;
    wp::int32 var_18;
    wp::int32 var_19;
    wp::int32 var_20;
    const wp::int32 var_21 = 2;
    wp::vec_t<3, wp::float32> var_22;
    wp::float32 var_23;
    wp::float32 var_24;
    wp::float32 var_25;
    bool var_26;
    const wp::int32 var_27 = 1;
    wp::int32 var_28;
    wp::int32 var_29;
    wp::int32 var_30;
    const wp::int32 var_31 = 3;
    wp::vec_t<3, wp::float32> var_32;
    wp::float32 var_33;
    wp::float32 var_34;
    wp::float32 var_35;
    bool var_36;
    const wp::int32 var_37 = 1;
    wp::int32 var_38;
    wp::int32 var_39;
    wp::int32 var_40;
    const wp::int32 var_41 = 4;
    wp::vec_t<3, wp::float32> var_42;
    wp::float32 var_43;
    wp::float32 var_44;
    wp::float32 var_45;
    bool var_46;
    const wp::int32 var_47 = 1;
    wp::int32 var_48;
    wp::int32 var_49;
    wp::int32 var_50;
    const wp::int32 var_51 = 5;
    wp::vec_t<3, wp::float32> var_52;
    wp::float32 var_53;
    wp::float32 var_54;
    wp::float32 var_55;
    bool var_56;
    const wp::int32 var_57 = 1;
    wp::int32 var_58;
    wp::int32 var_59;
    wp::int32 var_60;
    //---------
    // forward
    // def violated_planes(s: wp.vec3, sin_phi: float, k_mc: float, t: float, tol: float) -> int:       <L 176>
    // mask = 0                                                                               <L 178>
    // for i in range(6):                                                                     <L 179>
    // if wp.dot(plane_normal(i, sin_phi), s) - plane_limit(i, k_mc, t) > tol:                <L 180>
    var_2 = plane_normal_0(var_1, var_sin_phi);
    var_3 = wp::dot(var_2, var_s);
    var_4 = plane_limit_0(var_1, var_k_mc, var_t);
    var_5 = wp::sub(var_3, var_4);
    var_6 = (var_5 > var_tol);
    if (var_6) {
        // mask = mask | (1 << i)                                                             <L 181>
        var_8 = wp::lshift(var_7, var_1);
        var_9 = wp::bit_or(var_0, var_8);
    }
    var_10 = wp::where(var_6, var_9, var_0);
    // if wp.dot(plane_normal(i, sin_phi), s) - plane_limit(i, k_mc, t) > tol:                <L 180>
    var_12 = plane_normal_0(var_11, var_sin_phi);
    var_13 = wp::dot(var_12, var_s);
    var_14 = plane_limit_0(var_11, var_k_mc, var_t);
    var_15 = wp::sub(var_13, var_14);
    var_16 = (var_15 > var_tol);
    if (var_16) {
        // mask = mask | (1 << i)                                                             <L 181>
        var_18 = wp::lshift(var_17, var_11);
        var_19 = wp::bit_or(var_10, var_18);
    }
    var_20 = wp::where(var_16, var_19, var_10);
    // if wp.dot(plane_normal(i, sin_phi), s) - plane_limit(i, k_mc, t) > tol:                <L 180>
    var_22 = plane_normal_0(var_21, var_sin_phi);
    var_23 = wp::dot(var_22, var_s);
    var_24 = plane_limit_0(var_21, var_k_mc, var_t);
    var_25 = wp::sub(var_23, var_24);
    var_26 = (var_25 > var_tol);
    if (var_26) {
        // mask = mask | (1 << i)                                                             <L 181>
        var_28 = wp::lshift(var_27, var_21);
        var_29 = wp::bit_or(var_20, var_28);
    }
    var_30 = wp::where(var_26, var_29, var_20);
    // if wp.dot(plane_normal(i, sin_phi), s) - plane_limit(i, k_mc, t) > tol:                <L 180>
    var_32 = plane_normal_0(var_31, var_sin_phi);
    var_33 = wp::dot(var_32, var_s);
    var_34 = plane_limit_0(var_31, var_k_mc, var_t);
    var_35 = wp::sub(var_33, var_34);
    var_36 = (var_35 > var_tol);
    if (var_36) {
        // mask = mask | (1 << i)                                                             <L 181>
        var_38 = wp::lshift(var_37, var_31);
        var_39 = wp::bit_or(var_30, var_38);
    }
    var_40 = wp::where(var_36, var_39, var_30);
    // if wp.dot(plane_normal(i, sin_phi), s) - plane_limit(i, k_mc, t) > tol:                <L 180>
    var_42 = plane_normal_0(var_41, var_sin_phi);
    var_43 = wp::dot(var_42, var_s);
    var_44 = plane_limit_0(var_41, var_k_mc, var_t);
    var_45 = wp::sub(var_43, var_44);
    var_46 = (var_45 > var_tol);
    if (var_46) {
        // mask = mask | (1 << i)                                                             <L 181>
        var_48 = wp::lshift(var_47, var_41);
        var_49 = wp::bit_or(var_40, var_48);
    }
    var_50 = wp::where(var_46, var_49, var_40);
    // if wp.dot(plane_normal(i, sin_phi), s) - plane_limit(i, k_mc, t) > tol:                <L 180>
    var_52 = plane_normal_0(var_51, var_sin_phi);
    var_53 = wp::dot(var_52, var_s);
    var_54 = plane_limit_0(var_51, var_k_mc, var_t);
    var_55 = wp::sub(var_53, var_54);
    var_56 = (var_55 > var_tol);
    if (var_56) {
        // mask = mask | (1 << i)                                                             <L 181>
        var_58 = wp::lshift(var_57, var_51);
        var_59 = wp::bit_or(var_50, var_58);
    }
    var_60 = wp::where(var_56, var_59, var_50);
    // return mask                                                                            <L 182>
    return var_60;
}


// /work/main/src/matgns/mpm/return_mapping.py:70
static wp::vec_t<3, wp::float32> elastic_direction_0(
    wp::vec_t<3, wp::float32> var_g,
    wp::float32 var_lam_over_2g)
{
    //---------
    // primal vars
    const wp::int32 var_0 = 0;
    wp::float32 var_1;
    const wp::int32 var_2 = 1;
    wp::float32 var_3;
    wp::float32 var_4;
    const wp::int32 var_5 = 2;
    wp::float32 var_6;
    wp::float32 var_7;
    wp::float32 var_8;
    wp::float32 var_9;
    wp::float32 var_10;
    wp::vec_t<3, wp::float32> var_11;
    wp::vec_t<3, wp::float32> var_12;
    //---------
    // forward
    // def elastic_direction(g: wp.vec3, lam_over_2g: float) -> wp.vec3:                      <L 71>
    // tr = g[0] + g[1] + g[2]                                                                <L 73>
    var_1 = wp::extract(var_g, var_0);
    var_3 = wp::extract(var_g, var_2);
    var_4 = wp::add(var_1, var_3);
    var_6 = wp::extract(var_g, var_5);
    var_7 = wp::add(var_4, var_6);
    // return g + wp.vec3(lam_over_2g * tr, lam_over_2g * tr, lam_over_2g * tr)               <L 74>
    var_8 = wp::mul(var_lam_over_2g, var_7);
    var_9 = wp::mul(var_lam_over_2g, var_7);
    var_10 = wp::mul(var_lam_over_2g, var_7);
    var_11 = wp::vec_t<3, wp::float32>(var_8, var_9, var_10);
    var_12 = wp::add(var_g, var_11);
    return var_12;
}


// /work/main/src/matgns/mpm/return_mapping.py:106
static ReturnResult_a0f719c4 try_active_set_0(
    wp::vec_t<3, wp::float32> var_s_tr,
    wp::int32 var_a,
    wp::int32 var_b,
    wp::int32 var_c,
    wp::int32 var_k,
    wp::float32 var_sin_phi,
    wp::float32 var_sin_psi,
    wp::float32 var_k_mc,
    wp::float32 var_t,
    wp::float32 var_lam_over_2g,
    wp::float32 var_scale)
{
    //---------
    // primal vars
    ReturnResult_a0f719c4 var_0;
    const wp::float32 var_1 = 0.0;
    const wp::float32 var_2 = 0.0;
    const wp::float32 var_3 = 0.0;
    wp::vec_t<3, wp::float32> var_4;
    const wp::int32 var_5 = -1;
    wp::vec_t<3, wp::float32> var_6;
    wp::vec_t<3, wp::float32> var_7;
    wp::vec_t<3, wp::float32> var_8;
    wp::vec_t<3, wp::float32> var_9;
    wp::vec_t<3, wp::float32> var_10;
    wp::vec_t<3, wp::float32> var_11;
    wp::vec_t<3, wp::float32> var_12;
    wp::vec_t<3, wp::float32> var_13;
    wp::vec_t<3, wp::float32> var_14;
    wp::float32 var_15;
    wp::float32 var_16;
    wp::float32 var_17;
    wp::float32 var_18;
    wp::float32 var_19;
    wp::float32 var_20;
    wp::float32 var_21;
    wp::float32 var_22;
    wp::float32 var_23;
    wp::float32 var_24;
    wp::float32 var_25;
    wp::float32 var_26;
    const wp::float32 var_27 = 0.0;
    const wp::float32 var_28 = 0.0;
    const wp::float32 var_29 = 0.0;
    wp::vec_t<3, wp::float32> var_30;
    const wp::int32 var_31 = 1;
    bool var_32;
    wp::float32 var_33;
    const wp::float32 var_34 = 1e-07;
    bool var_35;
    wp::float32 var_36;
    const wp::float32 var_37 = 0.0;
    const wp::float32 var_38 = 0.0;
    wp::vec_t<3, wp::float32> var_39;
    const wp::int32 var_40 = 2;
    bool var_41;
    wp::float32 var_42;
    wp::float32 var_43;
    wp::float32 var_44;
    wp::float32 var_45;
    wp::float32 var_46;
    wp::float32 var_47;
    wp::float32 var_48;
    wp::float32 var_49;
    const wp::float32 var_50 = 1e-07;
    bool var_51;
    wp::float32 var_52;
    wp::float32 var_53;
    wp::float32 var_54;
    wp::float32 var_55;
    wp::float32 var_56;
    wp::float32 var_57;
    wp::float32 var_58;
    wp::float32 var_59;
    const wp::float32 var_60 = 0.0;
    wp::vec_t<3, wp::float32> var_61;
    wp::float32 var_62;
    wp::float32 var_63;
    wp::float32 var_64;
    wp::float32 var_65;
    wp::float32 var_66;
    wp::float32 var_67;
    wp::float32 var_68;
    wp::float32 var_69;
    wp::float32 var_70;
    wp::mat_t<3, 3, wp::float32> var_71;
    wp::float32 var_72;
    wp::float32 var_73;
    const wp::float32 var_74 = 1e-07;
    bool var_75;
    wp::mat_t<3, 3, wp::float32> var_76;
    wp::vec_t<3, wp::float32> var_77;
    wp::vec_t<3, wp::float32> var_78;
    wp::vec_t<3, wp::float32> var_79;
    wp::vec_t<3, wp::float32> var_80;
    wp::float32 var_81;
    bool var_82;
    const wp::int32 var_83 = 0;
    wp::float32 var_84;
    const wp::float32 var_85 = 1e-06;
    const wp::float32 var_86 = -1e-06;
    bool var_87;
    const wp::int32 var_88 = 1;
    wp::float32 var_89;
    const wp::float32 var_90 = -1e-06;
    bool var_91;
    const wp::int32 var_92 = 2;
    wp::float32 var_93;
    const wp::float32 var_94 = -1e-06;
    bool var_95;
    const wp::int32 var_96 = 0;
    wp::float32 var_97;
    wp::vec_t<3, wp::float32> var_98;
    const wp::int32 var_99 = 1;
    wp::float32 var_100;
    wp::vec_t<3, wp::float32> var_101;
    wp::vec_t<3, wp::float32> var_102;
    const wp::int32 var_103 = 2;
    wp::float32 var_104;
    wp::vec_t<3, wp::float32> var_105;
    wp::vec_t<3, wp::float32> var_106;
    wp::vec_t<3, wp::float32> var_107;
    wp::vec_t<3, wp::float32> var_108;
    wp::float32 var_109;
    const wp::float32 var_110 = 1e-05;
    wp::float32 var_111;
    bool var_112;
    const wp::int32 var_113 = 1;
    wp::int32 var_114;
    const wp::int32 var_115 = 1;
    bool var_116;
    const wp::int32 var_117 = 1;
    wp::int32 var_118;
    wp::int32 var_119;
    wp::int32 var_120;
    const wp::int32 var_121 = 2;
    bool var_122;
    const wp::int32 var_123 = 1;
    wp::int32 var_124;
    wp::int32 var_125;
    wp::int32 var_126;
    wp::vec_t<3, wp::float32> var_127;
    //---------
    // forward
    // def try_active_set(                                                                    <L 107>
    // res = ReturnResult()                                                                   <L 121>
    var_0 = ReturnResult_a0f719c4();
    // res.stress = s_tr                                                                      <L 122>
    var_0.stress = var_s_tr;
    // res.dlam = wp.vec3(0.0, 0.0, 0.0)                                                      <L 123>
    var_4 = wp::vec_t<3, wp::float32>(var_1, var_2, var_3);
    var_0.dlam = var_4;
    // res.active = FALLBACK                                                                  <L 124>
    var_0.active = var_5;
    // n_a = plane_normal(a, sin_phi)                                                         <L 125>
    var_6 = plane_normal_0(var_a, var_sin_phi);
    // n_b = plane_normal(b, sin_phi)                                                         <L 126>
    var_7 = plane_normal_0(var_b, var_sin_phi);
    // n_c = plane_normal(c, sin_phi)                                                         <L 127>
    var_8 = plane_normal_0(var_c, var_sin_phi);
    // e_a = elastic_direction(plane_normal(a, sin_psi), lam_over_2g)                         <L 129>
    var_9 = plane_normal_0(var_a, var_sin_psi);
    var_10 = elastic_direction_0(var_9, var_lam_over_2g);
    // e_b = elastic_direction(plane_normal(b, sin_psi), lam_over_2g)                         <L 130>
    var_11 = plane_normal_0(var_b, var_sin_psi);
    var_12 = elastic_direction_0(var_11, var_lam_over_2g);
    // e_c = elastic_direction(plane_normal(c, sin_psi), lam_over_2g)                         <L 131>
    var_13 = plane_normal_0(var_c, var_sin_psi);
    var_14 = elastic_direction_0(var_13, var_lam_over_2g);
    // r_a = (wp.dot(n_a, s_tr) - plane_limit(a, k_mc, t)) / scale                            <L 132>
    var_15 = wp::dot(var_6, var_s_tr);
    var_16 = plane_limit_0(var_a, var_k_mc, var_t);
    var_17 = wp::sub(var_15, var_16);
    var_18 = wp::div(var_17, var_scale);
    // r_b = (wp.dot(n_b, s_tr) - plane_limit(b, k_mc, t)) / scale                            <L 133>
    var_19 = wp::dot(var_7, var_s_tr);
    var_20 = plane_limit_0(var_b, var_k_mc, var_t);
    var_21 = wp::sub(var_19, var_20);
    var_22 = wp::div(var_21, var_scale);
    // r_c = (wp.dot(n_c, s_tr) - plane_limit(c, k_mc, t)) / scale                            <L 134>
    var_23 = wp::dot(var_8, var_s_tr);
    var_24 = plane_limit_0(var_c, var_k_mc, var_t);
    var_25 = wp::sub(var_23, var_24);
    var_26 = wp::div(var_25, var_scale);
    // dl = wp.vec3(0.0, 0.0, 0.0)                                                            <L 135>
    var_30 = wp::vec_t<3, wp::float32>(var_27, var_28, var_29);
    // if k == 1:                                                                             <L 136>
    var_32 = (var_k == var_31);
    if (var_32) {
        // m11 = wp.dot(n_a, e_a)                                                             <L 137>
        var_33 = wp::dot(var_6, var_10);
        // if m11 < 1.0e-7:                                                                   <L 138>
        var_35 = (var_33 < var_34);
        if (var_35) {
            // return res                                                                     <L 139>
            return var_0;
        }
        // dl = wp.vec3(r_a / m11, 0.0, 0.0)                                                  <L 140>
        var_36 = wp::div(var_18, var_33);
        var_39 = wp::vec_t<3, wp::float32>(var_36, var_37, var_38);
    }
    if (!var_32) {
        // elif k == 2:                                                                       <L 141>
        var_41 = (var_k == var_40);
        if (var_41) {
            // m11 = wp.dot(n_a, e_a)                                                         <L 142>
            var_42 = wp::dot(var_6, var_10);
            // m12 = wp.dot(n_a, e_b)                                                         <L 143>
            var_43 = wp::dot(var_6, var_12);
            // m21 = wp.dot(n_b, e_a)                                                         <L 144>
            var_44 = wp::dot(var_7, var_10);
            // m22 = wp.dot(n_b, e_b)                                                         <L 145>
            var_45 = wp::dot(var_7, var_12);
            // det2 = m11 * m22 - m12 * m21                                                   <L 146>
            var_46 = wp::mul(var_42, var_45);
            var_47 = wp::mul(var_43, var_44);
            var_48 = wp::sub(var_46, var_47);
            // if wp.abs(det2) < 1.0e-7:                                                      <L 147>
            var_49 = wp::abs(var_48);
            var_51 = (var_49 < var_50);
            if (var_51) {
                // return res                                                                 <L 148>
                return var_0;
            }
            // dl = wp.vec3((m22 * r_a - m12 * r_b) / det2, (m11 * r_b - m21 * r_a) / det2, 0.0)       <L 149>
            var_52 = wp::mul(var_45, var_18);
            var_53 = wp::mul(var_43, var_22);
            var_54 = wp::sub(var_52, var_53);
            var_55 = wp::div(var_54, var_48);
            var_56 = wp::mul(var_42, var_22);
            var_57 = wp::mul(var_44, var_18);
            var_58 = wp::sub(var_56, var_57);
            var_59 = wp::div(var_58, var_48);
            var_61 = wp::vec_t<3, wp::float32>(var_55, var_59, var_60);
        }
        if (!var_41) {
            // m = wp.mat33(                                                                  <L 151>
            // wp.dot(n_a, e_a), wp.dot(n_a, e_b), wp.dot(n_a, e_c),                          <L 152>
            var_62 = wp::dot(var_6, var_10);
            var_63 = wp::dot(var_6, var_12);
            var_64 = wp::dot(var_6, var_14);
            // wp.dot(n_b, e_a), wp.dot(n_b, e_b), wp.dot(n_b, e_c),                          <L 153>
            var_65 = wp::dot(var_7, var_10);
            var_66 = wp::dot(var_7, var_12);
            var_67 = wp::dot(var_7, var_14);
            // wp.dot(n_c, e_a), wp.dot(n_c, e_b), wp.dot(n_c, e_c),                          <L 154>
            var_68 = wp::dot(var_8, var_10);
            var_69 = wp::dot(var_8, var_12);
            var_70 = wp::dot(var_8, var_14);
            var_71 = wp::mat_t<3, 3, wp::float32>(var_62, var_63, var_64, var_65, var_66, var_67, var_68, var_69, var_70);
            // if wp.abs(wp.determinant(m)) < 1.0e-7:                                         <L 156>
            var_72 = wp::determinant(var_71);
            var_73 = wp::abs(var_72);
            var_75 = (var_73 < var_74);
            if (var_75) {
                // return res                                                                 <L 157>
                return var_0;
            }
            // dl = wp.inverse(m) * wp.vec3(r_a, r_b, r_c)                                    <L 158>
            var_76 = wp::inverse(var_71);
            var_77 = wp::vec_t<3, wp::float32>(var_18, var_22, var_26);
            var_78 = wp::mul(var_76, var_77);
        }
        var_79 = wp::where(var_41, var_61, var_78);
    }
    var_80 = wp::where(var_32, var_39, var_79);
    var_81 = wp::where(var_32, var_33, var_42);
    // if dl[0] < -MULTIPLIER_TOL or dl[1] < -MULTIPLIER_TOL or dl[2] < -MULTIPLIER_TOL:       <L 159>
    var_84 = wp::extract(var_80, var_83);
    var_87 = (var_84 < var_86);
    var_82 = var_87;
    if (!var_82) {
        var_89 = wp::extract(var_80, var_88);
        var_91 = (var_89 < var_90);
        var_82 = var_82 || var_91;
    }
    if (!var_82) {
        var_93 = wp::extract(var_80, var_92);
        var_95 = (var_93 < var_94);
        var_82 = var_82 || var_95;
    }
    if (var_82) {
        // return res                                                                         <L 160>
        return var_0;
    }
    // s_new = s_tr - scale * (dl[0] * e_a + dl[1] * e_b + dl[2] * e_c)                       <L 161>
    var_97 = wp::extract(var_80, var_96);
    var_98 = wp::mul(var_97, var_10);
    var_100 = wp::extract(var_80, var_99);
    var_101 = wp::mul(var_100, var_12);
    var_102 = wp::add(var_98, var_101);
    var_104 = wp::extract(var_80, var_103);
    var_105 = wp::mul(var_104, var_14);
    var_106 = wp::add(var_102, var_105);
    var_107 = wp::mul(var_scale, var_106);
    var_108 = wp::sub(var_s_tr, var_107);
    // if yield_value(s_new, sin_phi, k_mc, t) > YIELD_TOL * scale:                           <L 162>
    var_109 = yield_value_0(var_108, var_sin_phi, var_k_mc, var_t);
    var_111 = wp::mul(var_110, var_scale);
    var_112 = (var_109 > var_111);
    if (var_112) {
        // return res                                                                         <L 163>
        return var_0;
    }
    // mask = 1 << a                                                                          <L 164>
    var_114 = wp::lshift(var_113, var_a);
    // if k > 1:                                                                              <L 165>
    var_116 = (var_k > var_115);
    if (var_116) {
        // mask = mask | (1 << b)                                                             <L 166>
        var_118 = wp::lshift(var_117, var_b);
        var_119 = wp::bit_or(var_114, var_118);
    }
    var_120 = wp::where(var_116, var_119, var_114);
    // if k > 2:                                                                              <L 167>
    var_122 = (var_k > var_121);
    if (var_122) {
        // mask = mask | (1 << c)                                                             <L 168>
        var_124 = wp::lshift(var_123, var_c);
        var_125 = wp::bit_or(var_120, var_124);
    }
    var_126 = wp::where(var_122, var_125, var_120);
    // res.stress = s_new                                                                     <L 169>
    var_0.stress = var_108;
    // res.dlam = dl * scale                                                                  <L 170>
    var_127 = wp::mul(var_80, var_scale);
    var_0.dlam = var_127;
    // res.active = mask                                                                      <L 171>
    var_0.active = var_126;
    // return res                                                                             <L 172>
    return var_0;
}


// /work/main/src/matgns/mpm/return_mapping.py:185
static ReturnResult_a0f719c4 mohr_coulomb_return_0(
    wp::vec_t<3, wp::float32> var_s_tr,
    wp::float32 var_sin_phi,
    wp::float32 var_sin_psi,
    wp::float32 var_k_mc,
    wp::float32 var_t,
    wp::float32 var_lam_over_2g)
{
    //---------
    // primal vars
    const wp::int32 var_0 = 0;
    wp::float32 var_1;
    wp::float32 var_2;
    const wp::int32 var_3 = 2;
    wp::float32 var_4;
    wp::float32 var_5;
    wp::float32 var_6;
    wp::float32 var_7;
    const wp::float32 var_8 = 1.0;
    wp::float32 var_9;
    wp::float32 var_10;
    ReturnResult_a0f719c4 var_11;
    const wp::float32 var_12 = 0.0;
    const wp::float32 var_13 = 0.0;
    const wp::float32 var_14 = 0.0;
    wp::vec_t<3, wp::float32> var_15;
    const wp::int32 var_16 = 0;
    wp::float32 var_17;
    const wp::float32 var_18 = 1e-05;
    wp::float32 var_19;
    bool var_20;
    const wp::float32 var_21 = 0.0;
    wp::int32 var_22;
    const wp::int32 var_23 = 0;
    wp::int32 var_24;
    const wp::int32 var_25 = 1;
    wp::int32 var_26;
    const wp::int32 var_27 = 1;
    bool var_28;
    const wp::int32 var_29 = 1;
    ReturnResult_a0f719c4 var_30;
    wp::int32* var_31;
    const wp::int32 var_32 = 0;
    bool var_33;
    wp::int32 var_34;
    ReturnResult_a0f719c4 var_35;
    const wp::int32 var_36 = 1;
    wp::int32 var_37;
    const wp::int32 var_38 = 1;
    wp::int32 var_39;
    const wp::int32 var_40 = 1;
    bool var_41;
    const wp::int32 var_42 = 1;
    ReturnResult_a0f719c4 var_43;
    wp::int32* var_44;
    const wp::int32 var_45 = 0;
    bool var_46;
    wp::int32 var_47;
    ReturnResult_a0f719c4 var_48;
    const wp::int32 var_49 = 2;
    wp::int32 var_50;
    const wp::int32 var_51 = 1;
    wp::int32 var_52;
    const wp::int32 var_53 = 1;
    bool var_54;
    const wp::int32 var_55 = 1;
    ReturnResult_a0f719c4 var_56;
    wp::int32* var_57;
    const wp::int32 var_58 = 0;
    bool var_59;
    wp::int32 var_60;
    ReturnResult_a0f719c4 var_61;
    const wp::int32 var_62 = 3;
    wp::int32 var_63;
    const wp::int32 var_64 = 1;
    wp::int32 var_65;
    const wp::int32 var_66 = 1;
    bool var_67;
    const wp::int32 var_68 = 1;
    ReturnResult_a0f719c4 var_69;
    wp::int32* var_70;
    const wp::int32 var_71 = 0;
    bool var_72;
    wp::int32 var_73;
    ReturnResult_a0f719c4 var_74;
    const wp::int32 var_75 = 4;
    wp::int32 var_76;
    const wp::int32 var_77 = 1;
    wp::int32 var_78;
    const wp::int32 var_79 = 1;
    bool var_80;
    const wp::int32 var_81 = 1;
    ReturnResult_a0f719c4 var_82;
    wp::int32* var_83;
    const wp::int32 var_84 = 0;
    bool var_85;
    wp::int32 var_86;
    ReturnResult_a0f719c4 var_87;
    const wp::int32 var_88 = 5;
    wp::int32 var_89;
    const wp::int32 var_90 = 1;
    wp::int32 var_91;
    const wp::int32 var_92 = 1;
    bool var_93;
    const wp::int32 var_94 = 1;
    ReturnResult_a0f719c4 var_95;
    wp::int32* var_96;
    const wp::int32 var_97 = 0;
    bool var_98;
    wp::int32 var_99;
    ReturnResult_a0f719c4 var_100;
    const wp::int32 var_101 = 0;
    const wp::int32 var_102 = 1;
    wp::int32 var_103;
    const wp::int32 var_104 = 6;
    wp::range_t var_105;
    wp::int32 var_106;
    const wp::int32 var_107 = 1;
    wp::int32 var_108;
    const wp::int32 var_109 = 1;
    wp::int32 var_110;
    wp::int32 var_111;
    wp::int32 var_112;
    const wp::int32 var_113 = 0;
    bool var_114;
    const wp::int32 var_115 = 2;
    ReturnResult_a0f719c4 var_116;
    wp::int32* var_117;
    const wp::int32 var_118 = 0;
    bool var_119;
    wp::int32 var_120;
    ReturnResult_a0f719c4 var_121;
    const wp::int32 var_122 = 1;
    const wp::int32 var_123 = 1;
    wp::int32 var_124;
    const wp::int32 var_125 = 6;
    wp::range_t var_126;
    wp::int32 var_127;
    const wp::int32 var_128 = 1;
    wp::int32 var_129;
    const wp::int32 var_130 = 1;
    wp::int32 var_131;
    wp::int32 var_132;
    wp::int32 var_133;
    const wp::int32 var_134 = 0;
    bool var_135;
    const wp::int32 var_136 = 2;
    ReturnResult_a0f719c4 var_137;
    wp::int32* var_138;
    const wp::int32 var_139 = 0;
    bool var_140;
    wp::int32 var_141;
    ReturnResult_a0f719c4 var_142;
    const wp::int32 var_143 = 2;
    const wp::int32 var_144 = 1;
    wp::int32 var_145;
    const wp::int32 var_146 = 6;
    wp::range_t var_147;
    wp::int32 var_148;
    const wp::int32 var_149 = 1;
    wp::int32 var_150;
    const wp::int32 var_151 = 1;
    wp::int32 var_152;
    wp::int32 var_153;
    wp::int32 var_154;
    const wp::int32 var_155 = 0;
    bool var_156;
    const wp::int32 var_157 = 2;
    ReturnResult_a0f719c4 var_158;
    wp::int32* var_159;
    const wp::int32 var_160 = 0;
    bool var_161;
    wp::int32 var_162;
    ReturnResult_a0f719c4 var_163;
    const wp::int32 var_164 = 3;
    const wp::int32 var_165 = 1;
    wp::int32 var_166;
    const wp::int32 var_167 = 6;
    wp::range_t var_168;
    wp::int32 var_169;
    const wp::int32 var_170 = 1;
    wp::int32 var_171;
    const wp::int32 var_172 = 1;
    wp::int32 var_173;
    wp::int32 var_174;
    wp::int32 var_175;
    const wp::int32 var_176 = 0;
    bool var_177;
    const wp::int32 var_178 = 2;
    ReturnResult_a0f719c4 var_179;
    wp::int32* var_180;
    const wp::int32 var_181 = 0;
    bool var_182;
    wp::int32 var_183;
    ReturnResult_a0f719c4 var_184;
    const wp::int32 var_185 = 4;
    const wp::int32 var_186 = 1;
    wp::int32 var_187;
    const wp::int32 var_188 = 6;
    wp::range_t var_189;
    wp::int32 var_190;
    const wp::int32 var_191 = 1;
    wp::int32 var_192;
    const wp::int32 var_193 = 1;
    wp::int32 var_194;
    wp::int32 var_195;
    wp::int32 var_196;
    const wp::int32 var_197 = 0;
    bool var_198;
    const wp::int32 var_199 = 2;
    ReturnResult_a0f719c4 var_200;
    wp::int32* var_201;
    const wp::int32 var_202 = 0;
    bool var_203;
    wp::int32 var_204;
    ReturnResult_a0f719c4 var_205;
    const wp::int32 var_206 = 5;
    const wp::int32 var_207 = 1;
    wp::int32 var_208;
    const wp::int32 var_209 = 6;
    wp::range_t var_210;
    wp::int32 var_211;
    const wp::int32 var_212 = 1;
    wp::int32 var_213;
    const wp::int32 var_214 = 1;
    wp::int32 var_215;
    wp::int32 var_216;
    wp::int32 var_217;
    const wp::int32 var_218 = 0;
    bool var_219;
    const wp::int32 var_220 = 2;
    ReturnResult_a0f719c4 var_221;
    wp::int32* var_222;
    const wp::int32 var_223 = 0;
    bool var_224;
    wp::int32 var_225;
    ReturnResult_a0f719c4 var_226;
    const wp::int32 var_227 = 0;
    const wp::int32 var_228 = 1;
    wp::int32 var_229;
    const wp::int32 var_230 = 6;
    wp::range_t var_231;
    wp::int32 var_232;
    const wp::int32 var_233 = 1;
    wp::int32 var_234;
    const wp::int32 var_235 = 6;
    wp::range_t var_236;
    wp::int32 var_237;
    const wp::int32 var_238 = 1;
    wp::int32 var_239;
    const wp::int32 var_240 = 1;
    wp::int32 var_241;
    wp::int32 var_242;
    const wp::int32 var_243 = 1;
    wp::int32 var_244;
    wp::int32 var_245;
    wp::int32 var_246;
    const wp::int32 var_247 = 0;
    bool var_248;
    const wp::int32 var_249 = 3;
    ReturnResult_a0f719c4 var_250;
    wp::int32* var_251;
    const wp::int32 var_252 = 0;
    bool var_253;
    wp::int32 var_254;
    ReturnResult_a0f719c4 var_255;
    const wp::int32 var_256 = 1;
    const wp::int32 var_257 = 1;
    wp::int32 var_258;
    const wp::int32 var_259 = 6;
    wp::range_t var_260;
    wp::int32 var_261;
    const wp::int32 var_262 = 1;
    wp::int32 var_263;
    const wp::int32 var_264 = 6;
    wp::range_t var_265;
    wp::int32 var_266;
    const wp::int32 var_267 = 1;
    wp::int32 var_268;
    const wp::int32 var_269 = 1;
    wp::int32 var_270;
    wp::int32 var_271;
    const wp::int32 var_272 = 1;
    wp::int32 var_273;
    wp::int32 var_274;
    wp::int32 var_275;
    const wp::int32 var_276 = 0;
    bool var_277;
    const wp::int32 var_278 = 3;
    ReturnResult_a0f719c4 var_279;
    wp::int32* var_280;
    const wp::int32 var_281 = 0;
    bool var_282;
    wp::int32 var_283;
    ReturnResult_a0f719c4 var_284;
    const wp::int32 var_285 = 2;
    const wp::int32 var_286 = 1;
    wp::int32 var_287;
    const wp::int32 var_288 = 6;
    wp::range_t var_289;
    wp::int32 var_290;
    const wp::int32 var_291 = 1;
    wp::int32 var_292;
    const wp::int32 var_293 = 6;
    wp::range_t var_294;
    wp::int32 var_295;
    const wp::int32 var_296 = 1;
    wp::int32 var_297;
    const wp::int32 var_298 = 1;
    wp::int32 var_299;
    wp::int32 var_300;
    const wp::int32 var_301 = 1;
    wp::int32 var_302;
    wp::int32 var_303;
    wp::int32 var_304;
    const wp::int32 var_305 = 0;
    bool var_306;
    const wp::int32 var_307 = 3;
    ReturnResult_a0f719c4 var_308;
    wp::int32* var_309;
    const wp::int32 var_310 = 0;
    bool var_311;
    wp::int32 var_312;
    ReturnResult_a0f719c4 var_313;
    const wp::int32 var_314 = 3;
    const wp::int32 var_315 = 1;
    wp::int32 var_316;
    const wp::int32 var_317 = 6;
    wp::range_t var_318;
    wp::int32 var_319;
    const wp::int32 var_320 = 1;
    wp::int32 var_321;
    const wp::int32 var_322 = 6;
    wp::range_t var_323;
    wp::int32 var_324;
    const wp::int32 var_325 = 1;
    wp::int32 var_326;
    const wp::int32 var_327 = 1;
    wp::int32 var_328;
    wp::int32 var_329;
    const wp::int32 var_330 = 1;
    wp::int32 var_331;
    wp::int32 var_332;
    wp::int32 var_333;
    const wp::int32 var_334 = 0;
    bool var_335;
    const wp::int32 var_336 = 3;
    ReturnResult_a0f719c4 var_337;
    wp::int32* var_338;
    const wp::int32 var_339 = 0;
    bool var_340;
    wp::int32 var_341;
    ReturnResult_a0f719c4 var_342;
    const wp::int32 var_343 = 4;
    const wp::int32 var_344 = 1;
    wp::int32 var_345;
    const wp::int32 var_346 = 6;
    wp::range_t var_347;
    wp::int32 var_348;
    const wp::int32 var_349 = 1;
    wp::int32 var_350;
    const wp::int32 var_351 = 6;
    wp::range_t var_352;
    wp::int32 var_353;
    const wp::int32 var_354 = 1;
    wp::int32 var_355;
    const wp::int32 var_356 = 1;
    wp::int32 var_357;
    wp::int32 var_358;
    const wp::int32 var_359 = 1;
    wp::int32 var_360;
    wp::int32 var_361;
    wp::int32 var_362;
    const wp::int32 var_363 = 0;
    bool var_364;
    const wp::int32 var_365 = 3;
    ReturnResult_a0f719c4 var_366;
    wp::int32* var_367;
    const wp::int32 var_368 = 0;
    bool var_369;
    wp::int32 var_370;
    ReturnResult_a0f719c4 var_371;
    const wp::int32 var_372 = 5;
    const wp::int32 var_373 = 1;
    wp::int32 var_374;
    const wp::int32 var_375 = 6;
    wp::range_t var_376;
    wp::int32 var_377;
    const wp::int32 var_378 = 1;
    wp::int32 var_379;
    const wp::int32 var_380 = 6;
    wp::range_t var_381;
    wp::int32 var_382;
    const wp::int32 var_383 = 1;
    wp::int32 var_384;
    const wp::int32 var_385 = 1;
    wp::int32 var_386;
    wp::int32 var_387;
    const wp::int32 var_388 = 1;
    wp::int32 var_389;
    wp::int32 var_390;
    wp::int32 var_391;
    const wp::int32 var_392 = 0;
    bool var_393;
    const wp::int32 var_394 = 3;
    ReturnResult_a0f719c4 var_395;
    wp::int32* var_396;
    const wp::int32 var_397 = 0;
    bool var_398;
    wp::int32 var_399;
    ReturnResult_a0f719c4 var_400;
    wp::vec_t<3, wp::float32> var_401;
    const wp::float32 var_402 = 0.0;
    const wp::float32 var_403 = 0.0;
    const wp::float32 var_404 = 0.0;
    wp::vec_t<3, wp::float32> var_405;
    const wp::int32 var_406 = -1;
    //---------
    // forward
    // def mohr_coulomb_return(                                                               <L 186>
    // scale = wp.max(wp.max(wp.abs(s_tr[0]), wp.abs(s_tr[2])), wp.max(wp.max(k_mc, t), 1.0))       <L 195>
    var_1 = wp::extract(var_s_tr, var_0);
    var_2 = wp::abs(var_1);
    var_4 = wp::extract(var_s_tr, var_3);
    var_5 = wp::abs(var_4);
    var_6 = wp::max(var_2, var_5);
    var_7 = wp::max(var_k_mc, var_t);
    var_9 = wp::max(var_7, var_8);
    var_10 = wp::max(var_6, var_9);
    // res = ReturnResult()                                                                   <L 196>
    var_11 = ReturnResult_a0f719c4();
    // res.stress = s_tr                                                                      <L 197>
    var_11.stress = var_s_tr;
    // res.dlam = wp.vec3(0.0, 0.0, 0.0)                                                      <L 198>
    var_15 = wp::vec_t<3, wp::float32>(var_12, var_13, var_14);
    var_11.dlam = var_15;
    // res.active = ELASTIC                                                                   <L 199>
    var_11.active = var_16;
    // if yield_value(s_tr, sin_phi, k_mc, t) <= YIELD_TOL * scale:                           <L 200>
    var_17 = yield_value_0(var_s_tr, var_sin_phi, var_k_mc, var_t);
    var_19 = wp::mul(var_18, var_10);
    var_20 = (var_17 <= var_19);
    if (var_20) {
        // return res                                                                         <L 201>
        return var_11;
    }
    // violated = violated_planes(s_tr, sin_phi, k_mc, t, 0.0)                                <L 202>
    var_22 = violated_planes_0(var_s_tr, var_sin_phi, var_k_mc, var_t, var_21);
    // for a in range(6):                                                                     <L 203>
    // if (violated >> a) & 1 == 1:                                                           <L 204>
    var_24 = wp::rshift(var_22, var_23);
    var_26 = wp::bit_and(var_24, var_25);
    var_28 = (var_26 == var_27);
    if (var_28) {
        // res = try_active_set(s_tr, a, a, a, 1, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)       <L 205>
        var_30 = try_active_set_0(var_s_tr, var_23, var_23, var_23, var_29, var_sin_phi, var_sin_psi, var_k_mc, var_t, var_lam_over_2g, var_10);
        // if res.active > 0:                                                                 <L 206>
        var_31 = &((var_30).active);
        var_34 = wp::load(var_31);
        var_33 = (var_34 > var_32);
        if (var_33) {
            // return res                                                                     <L 207>
            return var_30;
        }
    }
    var_35 = wp::where(var_28, var_30, var_11);
    // if (violated >> a) & 1 == 1:                                                           <L 204>
    var_37 = wp::rshift(var_22, var_36);
    var_39 = wp::bit_and(var_37, var_38);
    var_41 = (var_39 == var_40);
    if (var_41) {
        // res = try_active_set(s_tr, a, a, a, 1, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)       <L 205>
        var_43 = try_active_set_0(var_s_tr, var_36, var_36, var_36, var_42, var_sin_phi, var_sin_psi, var_k_mc, var_t, var_lam_over_2g, var_10);
        // if res.active > 0:                                                                 <L 206>
        var_44 = &((var_43).active);
        var_47 = wp::load(var_44);
        var_46 = (var_47 > var_45);
        if (var_46) {
            // return res                                                                     <L 207>
            return var_43;
        }
    }
    var_48 = wp::where(var_41, var_43, var_35);
    // if (violated >> a) & 1 == 1:                                                           <L 204>
    var_50 = wp::rshift(var_22, var_49);
    var_52 = wp::bit_and(var_50, var_51);
    var_54 = (var_52 == var_53);
    if (var_54) {
        // res = try_active_set(s_tr, a, a, a, 1, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)       <L 205>
        var_56 = try_active_set_0(var_s_tr, var_49, var_49, var_49, var_55, var_sin_phi, var_sin_psi, var_k_mc, var_t, var_lam_over_2g, var_10);
        // if res.active > 0:                                                                 <L 206>
        var_57 = &((var_56).active);
        var_60 = wp::load(var_57);
        var_59 = (var_60 > var_58);
        if (var_59) {
            // return res                                                                     <L 207>
            return var_56;
        }
    }
    var_61 = wp::where(var_54, var_56, var_48);
    // if (violated >> a) & 1 == 1:                                                           <L 204>
    var_63 = wp::rshift(var_22, var_62);
    var_65 = wp::bit_and(var_63, var_64);
    var_67 = (var_65 == var_66);
    if (var_67) {
        // res = try_active_set(s_tr, a, a, a, 1, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)       <L 205>
        var_69 = try_active_set_0(var_s_tr, var_62, var_62, var_62, var_68, var_sin_phi, var_sin_psi, var_k_mc, var_t, var_lam_over_2g, var_10);
        // if res.active > 0:                                                                 <L 206>
        var_70 = &((var_69).active);
        var_73 = wp::load(var_70);
        var_72 = (var_73 > var_71);
        if (var_72) {
            // return res                                                                     <L 207>
            return var_69;
        }
    }
    var_74 = wp::where(var_67, var_69, var_61);
    // if (violated >> a) & 1 == 1:                                                           <L 204>
    var_76 = wp::rshift(var_22, var_75);
    var_78 = wp::bit_and(var_76, var_77);
    var_80 = (var_78 == var_79);
    if (var_80) {
        // res = try_active_set(s_tr, a, a, a, 1, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)       <L 205>
        var_82 = try_active_set_0(var_s_tr, var_75, var_75, var_75, var_81, var_sin_phi, var_sin_psi, var_k_mc, var_t, var_lam_over_2g, var_10);
        // if res.active > 0:                                                                 <L 206>
        var_83 = &((var_82).active);
        var_86 = wp::load(var_83);
        var_85 = (var_86 > var_84);
        if (var_85) {
            // return res                                                                     <L 207>
            return var_82;
        }
    }
    var_87 = wp::where(var_80, var_82, var_74);
    // if (violated >> a) & 1 == 1:                                                           <L 204>
    var_89 = wp::rshift(var_22, var_88);
    var_91 = wp::bit_and(var_89, var_90);
    var_93 = (var_91 == var_92);
    if (var_93) {
        // res = try_active_set(s_tr, a, a, a, 1, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)       <L 205>
        var_95 = try_active_set_0(var_s_tr, var_88, var_88, var_88, var_94, var_sin_phi, var_sin_psi, var_k_mc, var_t, var_lam_over_2g, var_10);
        // if res.active > 0:                                                                 <L 206>
        var_96 = &((var_95).active);
        var_99 = wp::load(var_96);
        var_98 = (var_99 > var_97);
        if (var_98) {
            // return res                                                                     <L 207>
            return var_95;
        }
    }
    var_100 = wp::where(var_93, var_95, var_87);
    // for a in range(6):                                                                     <L 208>
    // for b in range(a + 1, 6):                                                              <L 209>
    var_103 = wp::add(var_101, var_102);
    var_105 = wp::range(var_103, var_104);
    start_for_7:;
        if (iter_cmp(var_105) == 0) goto end_for_7;
        var_106 = wp::iter_next(var_105);
        // if (violated & ((1 << a) | (1 << b))) != 0:                                        <L 210>
        var_108 = wp::lshift(var_107, var_101);
        var_110 = wp::lshift(var_109, var_106);
        var_111 = wp::bit_or(var_108, var_110);
        var_112 = wp::bit_and(var_22, var_111);
        var_114 = (var_112 != var_113);
        if (var_114) {
            // res = try_active_set(s_tr, a, b, b, 2, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)       <L 211>
            var_116 = try_active_set_0(var_s_tr, var_101, var_106, var_106, var_115, var_sin_phi, var_sin_psi, var_k_mc, var_t, var_lam_over_2g, var_10);
            // if res.active > 0:                                                             <L 212>
            var_117 = &((var_116).active);
            var_120 = wp::load(var_117);
            var_119 = (var_120 > var_118);
            if (var_119) {
                // return res                                                                 <L 213>
                return var_116;
            }
        }
        var_121 = wp::where(var_114, var_116, var_100);
        wp::assign(var_100, var_121);
        goto start_for_7;
    end_for_7:;
    // for b in range(a + 1, 6):                                                              <L 209>
    var_124 = wp::add(var_122, var_123);
    var_126 = wp::range(var_124, var_125);
    start_for_10:;
        if (iter_cmp(var_126) == 0) goto end_for_10;
        var_127 = wp::iter_next(var_126);
        // if (violated & ((1 << a) | (1 << b))) != 0:                                        <L 210>
        var_129 = wp::lshift(var_128, var_122);
        var_131 = wp::lshift(var_130, var_127);
        var_132 = wp::bit_or(var_129, var_131);
        var_133 = wp::bit_and(var_22, var_132);
        var_135 = (var_133 != var_134);
        if (var_135) {
            // res = try_active_set(s_tr, a, b, b, 2, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)       <L 211>
            var_137 = try_active_set_0(var_s_tr, var_122, var_127, var_127, var_136, var_sin_phi, var_sin_psi, var_k_mc, var_t, var_lam_over_2g, var_10);
            // if res.active > 0:                                                             <L 212>
            var_138 = &((var_137).active);
            var_141 = wp::load(var_138);
            var_140 = (var_141 > var_139);
            if (var_140) {
                // return res                                                                 <L 213>
                return var_137;
            }
        }
        var_142 = wp::where(var_135, var_137, var_100);
        wp::assign(var_100, var_142);
        goto start_for_10;
    end_for_10:;
    // for b in range(a + 1, 6):                                                              <L 209>
    var_145 = wp::add(var_143, var_144);
    var_147 = wp::range(var_145, var_146);
    start_for_13:;
        if (iter_cmp(var_147) == 0) goto end_for_13;
        var_148 = wp::iter_next(var_147);
        // if (violated & ((1 << a) | (1 << b))) != 0:                                        <L 210>
        var_150 = wp::lshift(var_149, var_143);
        var_152 = wp::lshift(var_151, var_148);
        var_153 = wp::bit_or(var_150, var_152);
        var_154 = wp::bit_and(var_22, var_153);
        var_156 = (var_154 != var_155);
        if (var_156) {
            // res = try_active_set(s_tr, a, b, b, 2, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)       <L 211>
            var_158 = try_active_set_0(var_s_tr, var_143, var_148, var_148, var_157, var_sin_phi, var_sin_psi, var_k_mc, var_t, var_lam_over_2g, var_10);
            // if res.active > 0:                                                             <L 212>
            var_159 = &((var_158).active);
            var_162 = wp::load(var_159);
            var_161 = (var_162 > var_160);
            if (var_161) {
                // return res                                                                 <L 213>
                return var_158;
            }
        }
        var_163 = wp::where(var_156, var_158, var_100);
        wp::assign(var_100, var_163);
        goto start_for_13;
    end_for_13:;
    // for b in range(a + 1, 6):                                                              <L 209>
    var_166 = wp::add(var_164, var_165);
    var_168 = wp::range(var_166, var_167);
    start_for_16:;
        if (iter_cmp(var_168) == 0) goto end_for_16;
        var_169 = wp::iter_next(var_168);
        // if (violated & ((1 << a) | (1 << b))) != 0:                                        <L 210>
        var_171 = wp::lshift(var_170, var_164);
        var_173 = wp::lshift(var_172, var_169);
        var_174 = wp::bit_or(var_171, var_173);
        var_175 = wp::bit_and(var_22, var_174);
        var_177 = (var_175 != var_176);
        if (var_177) {
            // res = try_active_set(s_tr, a, b, b, 2, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)       <L 211>
            var_179 = try_active_set_0(var_s_tr, var_164, var_169, var_169, var_178, var_sin_phi, var_sin_psi, var_k_mc, var_t, var_lam_over_2g, var_10);
            // if res.active > 0:                                                             <L 212>
            var_180 = &((var_179).active);
            var_183 = wp::load(var_180);
            var_182 = (var_183 > var_181);
            if (var_182) {
                // return res                                                                 <L 213>
                return var_179;
            }
        }
        var_184 = wp::where(var_177, var_179, var_100);
        wp::assign(var_100, var_184);
        goto start_for_16;
    end_for_16:;
    // for b in range(a + 1, 6):                                                              <L 209>
    var_187 = wp::add(var_185, var_186);
    var_189 = wp::range(var_187, var_188);
    start_for_19:;
        if (iter_cmp(var_189) == 0) goto end_for_19;
        var_190 = wp::iter_next(var_189);
        // if (violated & ((1 << a) | (1 << b))) != 0:                                        <L 210>
        var_192 = wp::lshift(var_191, var_185);
        var_194 = wp::lshift(var_193, var_190);
        var_195 = wp::bit_or(var_192, var_194);
        var_196 = wp::bit_and(var_22, var_195);
        var_198 = (var_196 != var_197);
        if (var_198) {
            // res = try_active_set(s_tr, a, b, b, 2, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)       <L 211>
            var_200 = try_active_set_0(var_s_tr, var_185, var_190, var_190, var_199, var_sin_phi, var_sin_psi, var_k_mc, var_t, var_lam_over_2g, var_10);
            // if res.active > 0:                                                             <L 212>
            var_201 = &((var_200).active);
            var_204 = wp::load(var_201);
            var_203 = (var_204 > var_202);
            if (var_203) {
                // return res                                                                 <L 213>
                return var_200;
            }
        }
        var_205 = wp::where(var_198, var_200, var_100);
        wp::assign(var_100, var_205);
        goto start_for_19;
    end_for_19:;
    // for b in range(a + 1, 6):                                                              <L 209>
    var_208 = wp::add(var_206, var_207);
    var_210 = wp::range(var_208, var_209);
    start_for_22:;
        if (iter_cmp(var_210) == 0) goto end_for_22;
        var_211 = wp::iter_next(var_210);
        // if (violated & ((1 << a) | (1 << b))) != 0:                                        <L 210>
        var_213 = wp::lshift(var_212, var_206);
        var_215 = wp::lshift(var_214, var_211);
        var_216 = wp::bit_or(var_213, var_215);
        var_217 = wp::bit_and(var_22, var_216);
        var_219 = (var_217 != var_218);
        if (var_219) {
            // res = try_active_set(s_tr, a, b, b, 2, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)       <L 211>
            var_221 = try_active_set_0(var_s_tr, var_206, var_211, var_211, var_220, var_sin_phi, var_sin_psi, var_k_mc, var_t, var_lam_over_2g, var_10);
            // if res.active > 0:                                                             <L 212>
            var_222 = &((var_221).active);
            var_225 = wp::load(var_222);
            var_224 = (var_225 > var_223);
            if (var_224) {
                // return res                                                                 <L 213>
                return var_221;
            }
        }
        var_226 = wp::where(var_219, var_221, var_100);
        wp::assign(var_100, var_226);
        goto start_for_22;
    end_for_22:;
    // for a in range(6):                                                                     <L 214>
    // for b in range(a + 1, 6):                                                              <L 215>
    var_229 = wp::add(var_227, var_228);
    var_231 = wp::range(var_229, var_230);
    start_for_25:;
        if (iter_cmp(var_231) == 0) goto end_for_25;
        var_232 = wp::iter_next(var_231);
        // for c in range(b + 1, 6):                                                          <L 216>
        var_234 = wp::add(var_232, var_233);
        var_236 = wp::range(var_234, var_235);
        start_for_27:;
            if (iter_cmp(var_236) == 0) goto end_for_27;
            var_237 = wp::iter_next(var_236);
            // if (violated & ((1 << a) | (1 << b) | (1 << c))) != 0:                         <L 217>
            var_239 = wp::lshift(var_238, var_227);
            var_241 = wp::lshift(var_240, var_232);
            var_242 = wp::bit_or(var_239, var_241);
            var_244 = wp::lshift(var_243, var_237);
            var_245 = wp::bit_or(var_242, var_244);
            var_246 = wp::bit_and(var_22, var_245);
            var_248 = (var_246 != var_247);
            if (var_248) {
                // res = try_active_set(s_tr, a, b, c, 3, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)       <L 218>
                var_250 = try_active_set_0(var_s_tr, var_227, var_232, var_237, var_249, var_sin_phi, var_sin_psi, var_k_mc, var_t, var_lam_over_2g, var_10);
                // if res.active > 0:                                                         <L 219>
                var_251 = &((var_250).active);
                var_254 = wp::load(var_251);
                var_253 = (var_254 > var_252);
                if (var_253) {
                    // return res                                                             <L 220>
                    return var_250;
                }
            }
            var_255 = wp::where(var_248, var_250, var_100);
            wp::assign(var_100, var_255);
            goto start_for_27;
        end_for_27:;
        goto start_for_25;
    end_for_25:;
    // for b in range(a + 1, 6):                                                              <L 215>
    var_258 = wp::add(var_256, var_257);
    var_260 = wp::range(var_258, var_259);
    start_for_30:;
        if (iter_cmp(var_260) == 0) goto end_for_30;
        var_261 = wp::iter_next(var_260);
        // for c in range(b + 1, 6):                                                          <L 216>
        var_263 = wp::add(var_261, var_262);
        var_265 = wp::range(var_263, var_264);
        start_for_32:;
            if (iter_cmp(var_265) == 0) goto end_for_32;
            var_266 = wp::iter_next(var_265);
            // if (violated & ((1 << a) | (1 << b) | (1 << c))) != 0:                         <L 217>
            var_268 = wp::lshift(var_267, var_256);
            var_270 = wp::lshift(var_269, var_261);
            var_271 = wp::bit_or(var_268, var_270);
            var_273 = wp::lshift(var_272, var_266);
            var_274 = wp::bit_or(var_271, var_273);
            var_275 = wp::bit_and(var_22, var_274);
            var_277 = (var_275 != var_276);
            if (var_277) {
                // res = try_active_set(s_tr, a, b, c, 3, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)       <L 218>
                var_279 = try_active_set_0(var_s_tr, var_256, var_261, var_266, var_278, var_sin_phi, var_sin_psi, var_k_mc, var_t, var_lam_over_2g, var_10);
                // if res.active > 0:                                                         <L 219>
                var_280 = &((var_279).active);
                var_283 = wp::load(var_280);
                var_282 = (var_283 > var_281);
                if (var_282) {
                    // return res                                                             <L 220>
                    return var_279;
                }
            }
            var_284 = wp::where(var_277, var_279, var_100);
            wp::assign(var_100, var_284);
            goto start_for_32;
        end_for_32:;
        wp::assign(var_237, var_266);
        goto start_for_30;
    end_for_30:;
    // for b in range(a + 1, 6):                                                              <L 215>
    var_287 = wp::add(var_285, var_286);
    var_289 = wp::range(var_287, var_288);
    start_for_35:;
        if (iter_cmp(var_289) == 0) goto end_for_35;
        var_290 = wp::iter_next(var_289);
        // for c in range(b + 1, 6):                                                          <L 216>
        var_292 = wp::add(var_290, var_291);
        var_294 = wp::range(var_292, var_293);
        start_for_37:;
            if (iter_cmp(var_294) == 0) goto end_for_37;
            var_295 = wp::iter_next(var_294);
            // if (violated & ((1 << a) | (1 << b) | (1 << c))) != 0:                         <L 217>
            var_297 = wp::lshift(var_296, var_285);
            var_299 = wp::lshift(var_298, var_290);
            var_300 = wp::bit_or(var_297, var_299);
            var_302 = wp::lshift(var_301, var_295);
            var_303 = wp::bit_or(var_300, var_302);
            var_304 = wp::bit_and(var_22, var_303);
            var_306 = (var_304 != var_305);
            if (var_306) {
                // res = try_active_set(s_tr, a, b, c, 3, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)       <L 218>
                var_308 = try_active_set_0(var_s_tr, var_285, var_290, var_295, var_307, var_sin_phi, var_sin_psi, var_k_mc, var_t, var_lam_over_2g, var_10);
                // if res.active > 0:                                                         <L 219>
                var_309 = &((var_308).active);
                var_312 = wp::load(var_309);
                var_311 = (var_312 > var_310);
                if (var_311) {
                    // return res                                                             <L 220>
                    return var_308;
                }
            }
            var_313 = wp::where(var_306, var_308, var_100);
            wp::assign(var_100, var_313);
            goto start_for_37;
        end_for_37:;
        wp::assign(var_237, var_295);
        goto start_for_35;
    end_for_35:;
    // for b in range(a + 1, 6):                                                              <L 215>
    var_316 = wp::add(var_314, var_315);
    var_318 = wp::range(var_316, var_317);
    start_for_40:;
        if (iter_cmp(var_318) == 0) goto end_for_40;
        var_319 = wp::iter_next(var_318);
        // for c in range(b + 1, 6):                                                          <L 216>
        var_321 = wp::add(var_319, var_320);
        var_323 = wp::range(var_321, var_322);
        start_for_42:;
            if (iter_cmp(var_323) == 0) goto end_for_42;
            var_324 = wp::iter_next(var_323);
            // if (violated & ((1 << a) | (1 << b) | (1 << c))) != 0:                         <L 217>
            var_326 = wp::lshift(var_325, var_314);
            var_328 = wp::lshift(var_327, var_319);
            var_329 = wp::bit_or(var_326, var_328);
            var_331 = wp::lshift(var_330, var_324);
            var_332 = wp::bit_or(var_329, var_331);
            var_333 = wp::bit_and(var_22, var_332);
            var_335 = (var_333 != var_334);
            if (var_335) {
                // res = try_active_set(s_tr, a, b, c, 3, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)       <L 218>
                var_337 = try_active_set_0(var_s_tr, var_314, var_319, var_324, var_336, var_sin_phi, var_sin_psi, var_k_mc, var_t, var_lam_over_2g, var_10);
                // if res.active > 0:                                                         <L 219>
                var_338 = &((var_337).active);
                var_341 = wp::load(var_338);
                var_340 = (var_341 > var_339);
                if (var_340) {
                    // return res                                                             <L 220>
                    return var_337;
                }
            }
            var_342 = wp::where(var_335, var_337, var_100);
            wp::assign(var_100, var_342);
            goto start_for_42;
        end_for_42:;
        wp::assign(var_237, var_324);
        goto start_for_40;
    end_for_40:;
    // for b in range(a + 1, 6):                                                              <L 215>
    var_345 = wp::add(var_343, var_344);
    var_347 = wp::range(var_345, var_346);
    start_for_45:;
        if (iter_cmp(var_347) == 0) goto end_for_45;
        var_348 = wp::iter_next(var_347);
        // for c in range(b + 1, 6):                                                          <L 216>
        var_350 = wp::add(var_348, var_349);
        var_352 = wp::range(var_350, var_351);
        start_for_47:;
            if (iter_cmp(var_352) == 0) goto end_for_47;
            var_353 = wp::iter_next(var_352);
            // if (violated & ((1 << a) | (1 << b) | (1 << c))) != 0:                         <L 217>
            var_355 = wp::lshift(var_354, var_343);
            var_357 = wp::lshift(var_356, var_348);
            var_358 = wp::bit_or(var_355, var_357);
            var_360 = wp::lshift(var_359, var_353);
            var_361 = wp::bit_or(var_358, var_360);
            var_362 = wp::bit_and(var_22, var_361);
            var_364 = (var_362 != var_363);
            if (var_364) {
                // res = try_active_set(s_tr, a, b, c, 3, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)       <L 218>
                var_366 = try_active_set_0(var_s_tr, var_343, var_348, var_353, var_365, var_sin_phi, var_sin_psi, var_k_mc, var_t, var_lam_over_2g, var_10);
                // if res.active > 0:                                                         <L 219>
                var_367 = &((var_366).active);
                var_370 = wp::load(var_367);
                var_369 = (var_370 > var_368);
                if (var_369) {
                    // return res                                                             <L 220>
                    return var_366;
                }
            }
            var_371 = wp::where(var_364, var_366, var_100);
            wp::assign(var_100, var_371);
            goto start_for_47;
        end_for_47:;
        wp::assign(var_237, var_353);
        goto start_for_45;
    end_for_45:;
    // for b in range(a + 1, 6):                                                              <L 215>
    var_374 = wp::add(var_372, var_373);
    var_376 = wp::range(var_374, var_375);
    start_for_50:;
        if (iter_cmp(var_376) == 0) goto end_for_50;
        var_377 = wp::iter_next(var_376);
        // for c in range(b + 1, 6):                                                          <L 216>
        var_379 = wp::add(var_377, var_378);
        var_381 = wp::range(var_379, var_380);
        start_for_52:;
            if (iter_cmp(var_381) == 0) goto end_for_52;
            var_382 = wp::iter_next(var_381);
            // if (violated & ((1 << a) | (1 << b) | (1 << c))) != 0:                         <L 217>
            var_384 = wp::lshift(var_383, var_372);
            var_386 = wp::lshift(var_385, var_377);
            var_387 = wp::bit_or(var_384, var_386);
            var_389 = wp::lshift(var_388, var_382);
            var_390 = wp::bit_or(var_387, var_389);
            var_391 = wp::bit_and(var_22, var_390);
            var_393 = (var_391 != var_392);
            if (var_393) {
                // res = try_active_set(s_tr, a, b, c, 3, sin_phi, sin_psi, k_mc, t, lam_over_2g, scale)       <L 218>
                var_395 = try_active_set_0(var_s_tr, var_372, var_377, var_382, var_394, var_sin_phi, var_sin_psi, var_k_mc, var_t, var_lam_over_2g, var_10);
                // if res.active > 0:                                                         <L 219>
                var_396 = &((var_395).active);
                var_399 = wp::load(var_396);
                var_398 = (var_399 > var_397);
                if (var_398) {
                    // return res                                                             <L 220>
                    return var_395;
                }
            }
            var_400 = wp::where(var_393, var_395, var_100);
            wp::assign(var_100, var_400);
            goto start_for_52;
        end_for_52:;
        wp::assign(var_237, var_382);
        goto start_for_50;
    end_for_50:;
    // res.stress = wp.vec3(t, t, t)                                                          <L 223>
    var_401 = wp::vec_t<3, wp::float32>(var_t, var_t, var_t);
    var_100.stress = var_401;
    // res.dlam = wp.vec3(0.0, 0.0, 0.0)                                                      <L 224>
    var_405 = wp::vec_t<3, wp::float32>(var_402, var_403, var_404);
    var_100.dlam = var_405;
    // res.active = FALLBACK                                                                  <L 225>
    var_100.active = var_406;
    // return res                                                                             <L 226>
    return var_100;
}


// /work/main/src/matgns/mpm/return_mapping.py:229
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
    wp::vec_t<3, wp::float32> var_36;
    const wp::int32 var_37 = 2;
    bool var_38;
    wp::vec_t<3, wp::float32> var_39;
    const wp::int32 var_40 = 0;
    bool var_41;
    wp::vec_t<3, wp::float32> var_42;
    const wp::int32 var_43 = 1;
    wp::vec_t<3, wp::float32> var_44;
    wp::int32 var_45;
    wp::vec_t<3, wp::float32> var_46;
    wp::int32 var_47;
    ReturnResult_a0f719c4 var_48;
    wp::int32* var_49;
    const wp::int32 var_50 = 0;
    bool var_51;
    wp::int32 var_52;
    wp::vec_t<3, wp::float32>* var_53;
    wp::vec_t<3, wp::float32> var_54;
    wp::vec_t<3, wp::float32> var_55;
    const wp::int32 var_56 = 0;
    wp::float32 var_57;
    const wp::int32 var_58 = 1;
    wp::float32 var_59;
    const wp::int32 var_60 = 2;
    wp::float32 var_61;
    const wp::int32 var_62 = 0;
    bool var_63;
    const wp::int32 var_64 = 0;
    wp::float32 var_65;
    const wp::int32 var_66 = 1;
    wp::float32 var_67;
    const wp::int32 var_68 = 2;
    wp::float32 var_69;
    const wp::int32 var_70 = 1;
    bool var_71;
    const wp::int32 var_72 = 0;
    wp::float32 var_73;
    const wp::int32 var_74 = 1;
    wp::float32 var_75;
    const wp::int32 var_76 = 2;
    wp::float32 var_77;
    wp::float32 var_78;
    wp::float32 var_79;
    wp::float32 var_80;
    wp::float32 var_81;
    wp::float32 var_82;
    wp::float32 var_83;
    const wp::float32 var_84 = 0.5;
    wp::float32 var_85;
    wp::float32 var_86;
    const wp::float32 var_87 = 0.5;
    wp::float32 var_88;
    wp::float32 var_89;
    wp::float32 var_90;
    wp::float32 var_91;
    wp::float32 var_92;
    wp::float32 var_93;
    wp::float32 var_94;
    wp::vec_t<4, wp::float32> var_95;
    //---------
    // forward
    // def plane_strain_return(                                                               <L 230>
    // mean = 0.5 * (sig[0] + sig[1])                                                         <L 234>
    var_2 = wp::extract(var_sig, var_1);
    var_4 = wp::extract(var_sig, var_3);
    var_5 = wp::add(var_2, var_4);
    var_6 = wp::mul(var_0, var_5);
    // half = 0.5 * (sig[0] - sig[1])                                                         <L 235>
    var_9 = wp::extract(var_sig, var_8);
    var_11 = wp::extract(var_sig, var_10);
    var_12 = wp::sub(var_9, var_11);
    var_13 = wp::mul(var_7, var_12);
    // radius = wp.sqrt(half * half + sig[2] * sig[2])                                        <L 236>
    var_14 = wp::mul(var_13, var_13);
    var_16 = wp::extract(var_sig, var_15);
    var_18 = wp::extract(var_sig, var_17);
    var_19 = wp::mul(var_16, var_18);
    var_20 = wp::add(var_14, var_19);
    var_21 = wp::sqrt(var_20);
    // c2 = 1.0                                                                               <L 237>
    // s2 = 0.0                                                                               <L 238>
    // if radius > 0.0:                                                                       <L 239>
    var_25 = (var_21 > var_24);
    if (var_25) {
        // c2 = half / radius                                                                 <L 240>
        var_26 = wp::div(var_13, var_21);
        // s2 = sig[2] / radius                                                               <L 241>
        var_28 = wp::extract(var_sig, var_27);
        var_29 = wp::div(var_28, var_21);
    }
    var_30 = wp::where(var_25, var_26, var_22);
    var_31 = wp::where(var_25, var_29, var_23);
    // s_a = mean + radius                                                                    <L 242>
    var_32 = wp::add(var_6, var_21);
    // s_b = mean - radius                                                                    <L 243>
    var_33 = wp::sub(var_6, var_21);
    // s_z = sig[3]                                                                           <L 244>
    var_35 = wp::extract(var_sig, var_34);
    // trial = wp.vec3(s_a, s_b, s_z)                                                         <L 246>
    var_36 = wp::vec_t<3, wp::float32>(var_32, var_33, var_35);
    // zpos = 2                                                                               <L 247>
    // if s_z >= s_a:                                                                         <L 248>
    var_38 = (var_35 >= var_32);
    if (var_38) {
        // trial = wp.vec3(s_z, s_a, s_b)                                                     <L 249>
        var_39 = wp::vec_t<3, wp::float32>(var_35, var_32, var_33);
        // zpos = 0                                                                           <L 250>
    }
    if (!var_38) {
        // elif s_z >= s_b:                                                                   <L 251>
        var_41 = (var_35 >= var_33);
        if (var_41) {
            // trial = wp.vec3(s_a, s_z, s_b)                                                 <L 252>
            var_42 = wp::vec_t<3, wp::float32>(var_32, var_35, var_33);
            // zpos = 1                                                                       <L 253>
        }
        var_44 = wp::where(var_41, var_42, var_36);
        var_45 = wp::where(var_41, var_43, var_37);
    }
    var_46 = wp::where(var_38, var_39, var_44);
    var_47 = wp::where(var_38, var_40, var_45);
    // res = mohr_coulomb_return(trial, sin_phi, sin_psi, k_mc, t, lam_over_2g)               <L 254>
    var_48 = mohr_coulomb_return_0(var_46, var_sin_phi, var_sin_psi, var_k_mc, var_t, var_lam_over_2g);
    // if res.active == ELASTIC:                                                              <L 255>
    var_49 = &((var_48).active);
    var_52 = wp::load(var_49);
    var_51 = (var_52 == var_50);
    if (var_51) {
        // return sig                                                                         <L 256>
        return var_sig;
    }
    // out = res.stress                                                                       <L 257>
    var_53 = &((var_48).stress);
    var_55 = wp::load(var_53);
    var_54 = wp::copy(var_55);
    // new_a = out[0]                                                                         <L 258>
    var_57 = wp::extract(var_54, var_56);
    // new_b = out[1]                                                                         <L 259>
    var_59 = wp::extract(var_54, var_58);
    // new_z = out[2]                                                                         <L 260>
    var_61 = wp::extract(var_54, var_60);
    // if zpos == 0:                                                                          <L 261>
    var_63 = (var_47 == var_62);
    if (var_63) {
        // new_z = out[0]                                                                     <L 262>
        var_65 = wp::extract(var_54, var_64);
        // new_a = out[1]                                                                     <L 263>
        var_67 = wp::extract(var_54, var_66);
        // new_b = out[2]                                                                     <L 264>
        var_69 = wp::extract(var_54, var_68);
    }
    if (!var_63) {
        // elif zpos == 1:                                                                    <L 265>
        var_71 = (var_47 == var_70);
        if (var_71) {
            // new_a = out[0]                                                                 <L 266>
            var_73 = wp::extract(var_54, var_72);
            // new_z = out[1]                                                                 <L 267>
            var_75 = wp::extract(var_54, var_74);
            // new_b = out[2]                                                                 <L 268>
            var_77 = wp::extract(var_54, var_76);
        }
        var_78 = wp::where(var_71, var_73, var_57);
        var_79 = wp::where(var_71, var_77, var_59);
        var_80 = wp::where(var_71, var_75, var_61);
    }
    var_81 = wp::where(var_63, var_67, var_78);
    var_82 = wp::where(var_63, var_69, var_79);
    var_83 = wp::where(var_63, var_65, var_80);
    // new_mean = 0.5 * (new_a + new_b)                                                       <L 269>
    var_85 = wp::add(var_81, var_82);
    var_86 = wp::mul(var_84, var_85);
    // new_half = 0.5 * (new_a - new_b)                                                       <L 270>
    var_88 = wp::sub(var_81, var_82);
    var_89 = wp::mul(var_87, var_88);
    // return wp.vec4(new_mean + new_half * c2, new_mean - new_half * c2, new_half * s2, new_z)       <L 271>
    var_90 = wp::mul(var_89, var_30);
    var_91 = wp::add(var_86, var_90);
    var_92 = wp::mul(var_89, var_30);
    var_93 = wp::sub(var_86, var_92);
    var_94 = wp::mul(var_89, var_31);
    var_95 = wp::vec_t<4, wp::float32>(var_91, var_93, var_94, var_83);
    return var_95;
}


// /work/main/src/matgns/mpm/kernels.py:214
static wp::vec_t<4, wp::float32> constitutive_update_0(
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
    // def constitutive_update(                                                               <L 215>
    // de = 0.5 * (vel_grad + wp.transpose(vel_grad)) * dt  # plane strain: d eps_zz = 0       <L 224>
    var_1 = wp::transpose(var_vel_grad);
    var_2 = wp::add(var_vel_grad, var_1);
    var_3 = wp::mul(var_0, var_2);
    var_4 = wp::mul(var_3, var_dt);
    // spin = 0.5 * (vel_grad - wp.transpose(vel_grad)) * dt                                  <L 225>
    var_6 = wp::transpose(var_vel_grad);
    var_7 = wp::sub(var_vel_grad, var_6);
    var_8 = wp::mul(var_5, var_7);
    var_9 = wp::mul(var_8, var_dt);
    // sig = stress[p]                                                                        <L 226>
    var_10 = wp::address(var_stress, var_p);
    var_12 = wp::load(var_10);
    var_11 = wp::copy(var_12);
    // sig2 = wp.mat22(sig[0], sig[2], sig[2], sig[1])                                        <L 227>
    var_14 = wp::extract(var_11, var_13);
    var_16 = wp::extract(var_11, var_15);
    var_18 = wp::extract(var_11, var_17);
    var_20 = wp::extract(var_11, var_19);
    var_21 = wp::mat_t<2, 2, wp::float32>(var_14, var_16, var_18, var_20);
    // sig2 = sig2 + spin * sig2 - sig2 * spin                                                <L 228>
    var_22 = wp::mul(var_9, var_21);
    var_23 = wp::add(var_21, var_22);
    var_24 = wp::mul(var_21, var_9);
    var_25 = wp::sub(var_23, var_24);
    // tr = de[0, 0] + de[1, 1]                                                               <L 229>
    var_28 = wp::extract(var_4, var_26, var_27);
    var_31 = wp::extract(var_4, var_29, var_30);
    var_32 = wp::add(var_28, var_31);
    // sig2 = sig2 + sp.lam * tr * wp.identity(n=2, dtype=float) + 2.0 * sp.shear * de        <L 230>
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
    // trial = wp.vec4(sig2[0, 0], sig2[1, 1], 0.5 * (sig2[0, 1] + sig2[1, 0]), sig[3] + sp.lam * tr)       <L 231>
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
    // new_sig = plane_strain_return(trial, sp.sin_phi, sp.sin_psi, sp.k_mc, sp.tension, sp.lam / (2.0 * sp.shear))       <L 232>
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
    // stress[p] = new_sig                                                                    <L 233>
    wp::array_store(var_stress, var_p, var_79);
    // volume[p] = volume[p] * wp.determinant(wp.identity(n=2, dtype=float) + vel_grad * dt)       <L 234>
    var_84 = wp::address(var_volume, var_p);
    var_86 = wp::identity<2, wp::float32>();
    var_87 = wp::mul(var_vel_grad, var_dt);
    var_88 = wp::add(var_86, var_87);
    var_89 = wp::determinant(var_88);
    var_91 = wp::load(var_84);
    var_90 = wp::mul(var_91, var_89);
    wp::array_store(var_volume, var_p, var_90);
    // return new_sig                                                                         <L 235>
    return var_79;
}


// /work/main/src/matgns/mpm/kernels.py:84
static void adj_grid_coord_0(
    wp::vec_t<2, wp::float32> var_x,
    GridSpec_51e05df9 var_grid,
    wp::vec_t<2, wp::float32> & adj_x,
    GridSpec_51e05df9 & adj_grid,
    wp::vec_t<2, wp::float32> & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/main/src/matgns/mpm/kernels.py:50
static void adj_shape_weights_0(
    wp::float32 var_fx,
    wp::int32 var_shape,
    wp::float32 & adj_fx,
    wp::int32 & adj_shape,
    wp::vec_t<4, wp::float32> & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/main/src/matgns/mpm/kernels.py:62
static void adj_shape_grads_0(
    wp::float32 var_fx,
    wp::int32 var_shape,
    wp::float32 & adj_fx,
    wp::int32 & adj_shape,
    wp::vec_t<3, wp::float32> & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/main/src/matgns/mpm/kernels.py:72
static void adj_support_0(
    wp::int32 var_shape,
    wp::int32 & adj_shape,
    wp::int32 & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/main/src/matgns/mpm/kernels.py:79
static void adj_node_index_0(
    wp::int32 var_scene,
    wp::int32 var_i,
    wp::int32 var_j,
    GridSpec_51e05df9 var_grid,
    wp::int32 & adj_scene,
    wp::int32 & adj_i,
    wp::int32 & adj_j,
    GridSpec_51e05df9 & adj_grid,
    wp::int32 & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/main/src/matgns/mpm/kernels.py:196
static void adj_velocity_gradient_0(
    wp::int32 var_p,
    wp::int32 var_s,
    wp::vec_t<2, wp::float32> var_x,
    GridSpec_51e05df9 var_grid,
    wp::array_t<wp::vec_t<2, wp::float32>> var_grid_v,
    wp::int32 & adj_p,
    wp::int32 & adj_s,
    wp::vec_t<2, wp::float32> & adj_x,
    GridSpec_51e05df9 & adj_grid,
    wp::array_t<wp::vec_t<2, wp::float32>> & adj_grid_v,
    wp::mat_t<2, 2, wp::float32> & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/main/src/matgns/mpm/return_mapping.py:77
static void adj_sort_desc_0(
    wp::vec_t<3, wp::float32> var_s,
    wp::vec_t<3, wp::float32> & adj_s,
    wp::vec_t<3, wp::float32> & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/main/src/matgns/mpm/return_mapping.py:97
static void adj_yield_value_0(
    wp::vec_t<3, wp::float32> var_s,
    wp::float32 var_sin_phi,
    wp::float32 var_k_mc,
    wp::float32 var_t,
    wp::vec_t<3, wp::float32> & adj_s,
    wp::float32 & adj_sin_phi,
    wp::float32 & adj_k_mc,
    wp::float32 & adj_t,
    wp::float32 & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/main/src/matgns/mpm/return_mapping.py:47
static void adj_plane_normal_0(
    wp::int32 var_i,
    wp::float32 var_s,
    wp::int32 & adj_i,
    wp::float32 & adj_s,
    wp::vec_t<3, wp::float32> & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/main/src/matgns/mpm/return_mapping.py:63
static void adj_plane_limit_0(
    wp::int32 var_i,
    wp::float32 var_k_mc,
    wp::float32 var_t,
    wp::int32 & adj_i,
    wp::float32 & adj_k_mc,
    wp::float32 & adj_t,
    wp::float32 & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/main/src/matgns/mpm/return_mapping.py:175
static void adj_violated_planes_0(
    wp::vec_t<3, wp::float32> var_s,
    wp::float32 var_sin_phi,
    wp::float32 var_k_mc,
    wp::float32 var_t,
    wp::float32 var_tol,
    wp::vec_t<3, wp::float32> & adj_s,
    wp::float32 & adj_sin_phi,
    wp::float32 & adj_k_mc,
    wp::float32 & adj_t,
    wp::float32 & adj_tol,
    wp::int32 & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/main/src/matgns/mpm/return_mapping.py:70
static void adj_elastic_direction_0(
    wp::vec_t<3, wp::float32> var_g,
    wp::float32 var_lam_over_2g,
    wp::vec_t<3, wp::float32> & adj_g,
    wp::float32 & adj_lam_over_2g,
    wp::vec_t<3, wp::float32> & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/main/src/matgns/mpm/return_mapping.py:106
static void adj_try_active_set_0(
    wp::vec_t<3, wp::float32> var_s_tr,
    wp::int32 var_a,
    wp::int32 var_b,
    wp::int32 var_c,
    wp::int32 var_k,
    wp::float32 var_sin_phi,
    wp::float32 var_sin_psi,
    wp::float32 var_k_mc,
    wp::float32 var_t,
    wp::float32 var_lam_over_2g,
    wp::float32 var_scale,
    wp::vec_t<3, wp::float32> & adj_s_tr,
    wp::int32 & adj_a,
    wp::int32 & adj_b,
    wp::int32 & adj_c,
    wp::int32 & adj_k,
    wp::float32 & adj_sin_phi,
    wp::float32 & adj_sin_psi,
    wp::float32 & adj_k_mc,
    wp::float32 & adj_t,
    wp::float32 & adj_lam_over_2g,
    wp::float32 & adj_scale,
    ReturnResult_a0f719c4 & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/main/src/matgns/mpm/return_mapping.py:185
static void adj_mohr_coulomb_return_0(
    wp::vec_t<3, wp::float32> var_s_tr,
    wp::float32 var_sin_phi,
    wp::float32 var_sin_psi,
    wp::float32 var_k_mc,
    wp::float32 var_t,
    wp::float32 var_lam_over_2g,
    wp::vec_t<3, wp::float32> & adj_s_tr,
    wp::float32 & adj_sin_phi,
    wp::float32 & adj_sin_psi,
    wp::float32 & adj_k_mc,
    wp::float32 & adj_t,
    wp::float32 & adj_lam_over_2g,
    ReturnResult_a0f719c4 & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/main/src/matgns/mpm/return_mapping.py:229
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
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/main/src/matgns/mpm/kernels.py:214
static void adj_constitutive_update_0(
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
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}

struct wp_args_grid_update_2509da30 {
    GridSpec_51e05df9 grid;
    wp::float32 dt;
    wp::float32 damping;
    wp::float32 wall_friction;
    wp::array_t<wp::float32> grid_m;
    wp::array_t<wp::vec_t<2, wp::float32>> grid_mv;
    wp::array_t<wp::vec_t<2, wp::float32>> grid_f;
    wp::array_t<wp::vec_t<2, wp::float32>> grid_v_old;
    wp::array_t<wp::vec_t<2, wp::float32>> grid_v;
};


template <bool wp_linear_contiguous>
static void grid_update_2509da30_cpu_kernel_forward(
    wp::launch_bounds_t<1> dim,
    size_t task_index,
    wp_args_grid_update_2509da30 *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;
    wp_args_grid_update_2509da30 wp_contiguous_args;
    if constexpr (wp_linear_contiguous)
    {
        wp_contiguous_args = *_wp_args;
        wp_contiguous_args.grid_m.strides[0] = sizeof(wp::float32);
        wp_contiguous_args.grid_mv.strides[0] = sizeof(wp::vec_t<2, wp::float32>);
        wp_contiguous_args.grid_f.strides[0] = sizeof(wp::vec_t<2, wp::float32>);
        wp_contiguous_args.grid_v_old.strides[0] = sizeof(wp::vec_t<2, wp::float32>);
        wp_contiguous_args.grid_v.strides[0] = sizeof(wp::vec_t<2, wp::float32>);
        _wp_args = &wp_contiguous_args;
    }
    //---------
    // argument vars
    GridSpec_51e05df9 var_grid = _wp_args->grid;
    wp::float32 var_dt = _wp_args->dt;
    wp::float32 var_damping = _wp_args->damping;
    wp::float32 var_wall_friction = _wp_args->wall_friction;
    wp::array_t<wp::float32> var_grid_m = _wp_args->grid_m;
    wp::array_t<wp::vec_t<2, wp::float32>> var_grid_mv = _wp_args->grid_mv;
    wp::array_t<wp::vec_t<2, wp::float32>> var_grid_f = _wp_args->grid_f;
    wp::array_t<wp::vec_t<2, wp::float32>> var_grid_v_old = _wp_args->grid_v_old;
    wp::array_t<wp::vec_t<2, wp::float32>> var_grid_v = _wp_args->grid_v;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::float32* var_1;
    wp::float32 var_2;
    wp::float32 var_3;
    wp::float32* var_4;
    bool var_5;
    wp::float32 var_6;
    const wp::float32 var_7 = 0.0;
    const wp::float32 var_8 = 0.0;
    wp::vec_t<2, wp::float32> var_9;
    const wp::float32 var_10 = 0.0;
    const wp::float32 var_11 = 0.0;
    wp::vec_t<2, wp::float32> var_12;
    wp::vec_t<2, wp::float32>* var_13;
    wp::vec_t<2, wp::float32> var_14;
    wp::vec_t<2, wp::float32> var_15;
    wp::vec_t<2, wp::float32>* var_16;
    wp::vec_t<2, wp::float32> var_17;
    wp::vec_t<2, wp::float32> var_18;
    const wp::int32 var_19 = 0;
    wp::float32 var_20;
    const wp::int32 var_21 = 0;
    wp::float32 var_22;
    wp::float32 var_23;
    wp::float32 var_24;
    const wp::int32 var_25 = 0;
    wp::float32 var_26;
    wp::float32 var_27;
    wp::float32 var_28;
    wp::float32 var_29;
    const wp::int32 var_30 = 1;
    wp::float32 var_31;
    const wp::int32 var_32 = 1;
    wp::float32 var_33;
    wp::float32 var_34;
    wp::float32 var_35;
    const wp::int32 var_36 = 1;
    wp::float32 var_37;
    wp::float32 var_38;
    wp::float32 var_39;
    wp::float32 var_40;
    wp::vec_t<2, wp::float32> var_41;
    wp::vec_t<2, wp::float32> var_42;
    wp::vec_t<2, wp::float32> var_43;
    wp::vec_t<2, wp::float32> var_44;
    wp::int32* var_45;
    wp::int32 var_46;
    wp::int32 var_47;
    wp::int32* var_48;
    wp::int32 var_49;
    wp::int32 var_50;
    wp::int32* var_51;
    wp::int32 var_52;
    wp::int32 var_53;
    wp::int32* var_54;
    wp::int32 var_55;
    wp::int32 var_56;
    wp::float32 var_57;
    wp::float32* var_58;
    wp::float32 var_59;
    wp::float32 var_60;
    wp::int32* var_61;
    wp::int32 var_62;
    wp::int32 var_63;
    wp::float32 var_64;
    wp::float32* var_65;
    wp::float32 var_66;
    wp::float32 var_67;
    const wp::float32 var_68 = 1e-06;
    wp::float32* var_69;
    wp::float32 var_70;
    wp::float32 var_71;
    bool var_72;
    bool var_73;
    wp::float32* var_74;
    wp::float32 var_75;
    wp::float32 var_76;
    bool var_77;
    const wp::int32 var_78 = 0;
    wp::float32 var_79;
    wp::float32* var_80;
    wp::float32 var_81;
    wp::float32 var_82;
    bool var_83;
    const wp::int32 var_84 = 0;
    wp::float32 var_85;
    wp::float32 var_86;
    wp::float32 var_87;
    const wp::float32 var_88 = 0.0;
    const wp::int32 var_89 = 1;
    wp::float32 var_90;
    wp::vec_t<2, wp::float32> var_91;
    const wp::int32 var_92 = 1;
    wp::float32 var_93;
    const wp::float32 var_94 = 0.0;
    bool var_95;
    wp::float32 var_96;
    wp::float32 var_97;
    wp::float32 var_98;
    wp::float32 var_99;
    wp::float32 var_100;
    wp::float32 var_101;
    const wp::float32 var_102 = 0.0;
    wp::float32 var_103;
    wp::float32 var_104;
    wp::float32 var_105;
    const wp::float32 var_106 = 0.0;
    wp::vec_t<2, wp::float32> var_107;
    wp::vec_t<2, wp::float32> var_108;
    wp::vec_t<2, wp::float32> var_109;
    bool var_110;
    bool var_111;
    wp::float32* var_112;
    wp::float32 var_113;
    wp::float32 var_114;
    bool var_115;
    const wp::int32 var_116 = 1;
    wp::float32 var_117;
    wp::float32* var_118;
    wp::float32 var_119;
    wp::float32 var_120;
    bool var_121;
    const wp::int32 var_122 = 1;
    wp::float32 var_123;
    wp::float32 var_124;
    wp::float32 var_125;
    const wp::int32 var_126 = 0;
    wp::float32 var_127;
    const wp::float32 var_128 = 0.0;
    wp::vec_t<2, wp::float32> var_129;
    const wp::int32 var_130 = 0;
    wp::float32 var_131;
    const wp::float32 var_132 = 0.0;
    bool var_133;
    wp::float32 var_134;
    wp::float32 var_135;
    wp::float32 var_136;
    wp::float32 var_137;
    wp::float32 var_138;
    wp::float32 var_139;
    const wp::float32 var_140 = 0.0;
    wp::float32 var_141;
    wp::float32 var_142;
    wp::float32 var_143;
    wp::float32 var_144;
    const wp::float32 var_145 = 0.0;
    wp::vec_t<2, wp::float32> var_146;
    wp::vec_t<2, wp::float32> var_147;
    wp::vec_t<2, wp::float32> var_148;
    wp::float32 var_149;
    wp::float32 var_150;
    wp::float32 var_151;
    //---------
    // forward
    // def grid_update(                                                                       <L 134>
    // idx = wp.tid()                                                                         <L 150>
    var_0 = builtin_tid1d();
    // m = grid_m[idx]                                                                        <L 151>
    var_1 = wp::address(var_grid_m, var_0);
    var_3 = wp::load(var_1);
    var_2 = wp::copy(var_3);
    // if m <= grid.mass_threshold:                                                           <L 152>
    var_4 = &((var_grid).mass_threshold);
    var_6 = wp::load(var_4);
    var_5 = (var_2 <= var_6);
    if (var_5) {
        // grid_v_old[idx] = wp.vec2(0.0, 0.0)                                                <L 153>
        var_9 = wp::vec_t<2, wp::float32>(var_7, var_8);
        wp::array_store(var_grid_v_old, var_0, var_9);
        // grid_v[idx] = wp.vec2(0.0, 0.0)                                                    <L 154>
        var_12 = wp::vec_t<2, wp::float32>(var_10, var_11);
        wp::array_store(var_grid_v, var_0, var_12);
        // return                                                                             <L 155>
        return;
    }
    // v_old = grid_mv[idx] / m                                                               <L 156>
    var_13 = wp::address(var_grid_mv, var_0);
    var_15 = wp::load(var_13);
    var_14 = wp::div(var_15, var_2);
    // f = grid_f[idx]                                                                        <L 157>
    var_16 = wp::address(var_grid_f, var_0);
    var_18 = wp::load(var_16);
    var_17 = wp::copy(var_18);
    // f_damped = wp.vec2(                                                                    <L 159>
    // f[0] - damping * wp.abs(f[0]) * wp.sign(v_old[0]),                                     <L 160>
    var_20 = wp::extract(var_17, var_19);
    var_22 = wp::extract(var_17, var_21);
    var_23 = wp::abs(var_22);
    var_24 = wp::mul(var_damping, var_23);
    var_26 = wp::extract(var_14, var_25);
    var_27 = wp::sign(var_26);
    var_28 = wp::mul(var_24, var_27);
    var_29 = wp::sub(var_20, var_28);
    // f[1] - damping * wp.abs(f[1]) * wp.sign(v_old[1]),                                     <L 161>
    var_31 = wp::extract(var_17, var_30);
    var_33 = wp::extract(var_17, var_32);
    var_34 = wp::abs(var_33);
    var_35 = wp::mul(var_damping, var_34);
    var_37 = wp::extract(var_14, var_36);
    var_38 = wp::sign(var_37);
    var_39 = wp::mul(var_35, var_38);
    var_40 = wp::sub(var_31, var_39);
    var_41 = wp::vec_t<2, wp::float32>(var_29, var_40);
    // acc = f_damped / m                                                                     <L 163>
    var_42 = wp::div(var_41, var_2);
    // v_new = v_old + acc * dt                                                               <L 164>
    var_43 = wp::mul(var_42, var_dt);
    var_44 = wp::add(var_14, var_43);
    // j = idx % grid.ny                                                                      <L 165>
    var_45 = &((var_grid).ny);
    var_47 = wp::load(var_45);
    var_46 = wp::mod(var_0, var_47);
    // i = (idx / grid.ny) % grid.nx                                                          <L 166>
    var_48 = &((var_grid).ny);
    var_50 = wp::load(var_48);
    var_49 = wp::div(var_0, var_50);
    var_51 = &((var_grid).nx);
    var_53 = wp::load(var_51);
    var_52 = wp::mod(var_49, var_53);
    // xi = float(i - grid.pad) * grid.dx                                                     <L 167>
    var_54 = &((var_grid).pad);
    var_56 = wp::load(var_54);
    var_55 = wp::sub(var_52, var_56);
    var_57 = wp::float(var_55);
    var_58 = &((var_grid).dx);
    var_60 = wp::load(var_58);
    var_59 = wp::mul(var_57, var_60);
    // yj = float(j - grid.pad) * grid.dx                                                     <L 168>
    var_61 = &((var_grid).pad);
    var_63 = wp::load(var_61);
    var_62 = wp::sub(var_46, var_63);
    var_64 = wp::float(var_62);
    var_65 = &((var_grid).dx);
    var_67 = wp::load(var_65);
    var_66 = wp::mul(var_64, var_67);
    // eps = 1.0e-6 * grid.dx                                                                 <L 169>
    var_69 = &((var_grid).dx);
    var_71 = wp::load(var_69);
    var_70 = wp::mul(var_68, var_71);
    // if xi <= eps or xi >= grid.length_x - eps:                                             <L 171>
    var_73 = (var_59 <= var_70);
    var_72 = var_73;
    if (!var_72) {
        var_74 = &((var_grid).length_x);
        var_76 = wp::load(var_74);
        var_75 = wp::sub(var_76, var_70);
        var_77 = (var_59 >= var_75);
        var_72 = var_72 || var_77;
    }
    if (var_72) {
        // a_n = acc[0]                                                                       <L 172>
        var_79 = wp::extract(var_42, var_78);
        // if xi >= grid.length_x - eps:                                                      <L 173>
        var_80 = &((var_grid).length_x);
        var_82 = wp::load(var_80);
        var_81 = wp::sub(var_82, var_70);
        var_83 = (var_59 >= var_81);
        if (var_83) {
            // a_n = -acc[0]                                                                  <L 174>
            var_85 = wp::extract(var_42, var_84);
            var_86 = wp::neg(var_85);
        }
        var_87 = wp::where(var_83, var_86, var_79);
        // v_old = wp.vec2(0.0, v_old[1])                                                     <L 175>
        var_90 = wp::extract(var_14, var_89);
        var_91 = wp::vec_t<2, wp::float32>(var_88, var_90);
        // v_t = v_new[1]                                                                     <L 176>
        var_93 = wp::extract(var_44, var_92);
        // if a_n < 0.0:                                                                      <L 177>
        var_95 = (var_87 < var_94);
        if (var_95) {
            // dv = wall_friction * (-a_n) * dt                                               <L 178>
            var_96 = wp::neg(var_87);
            var_97 = wp::mul(var_wall_friction, var_96);
            var_98 = wp::mul(var_97, var_dt);
            // v_t = wp.sign(v_t) * wp.max(wp.abs(v_t) - dv, 0.0)                             <L 179>
            var_99 = wp::sign(var_93);
            var_100 = wp::abs(var_93);
            var_101 = wp::sub(var_100, var_98);
            var_103 = wp::max(var_101, var_102);
            var_104 = wp::mul(var_99, var_103);
        }
        var_105 = wp::where(var_95, var_104, var_93);
        // v_new = wp.vec2(0.0, v_t)                                                          <L 180>
        var_107 = wp::vec_t<2, wp::float32>(var_106, var_105);
    }
    var_108 = wp::where(var_72, var_91, var_14);
    var_109 = wp::where(var_72, var_107, var_44);
    // if yj <= eps or yj >= grid.length_y - eps:                                             <L 182>
    var_111 = (var_66 <= var_70);
    var_110 = var_111;
    if (!var_110) {
        var_112 = &((var_grid).length_y);
        var_114 = wp::load(var_112);
        var_113 = wp::sub(var_114, var_70);
        var_115 = (var_66 >= var_113);
        var_110 = var_110 || var_115;
    }
    if (var_110) {
        // a_n = acc[1]                                                                       <L 183>
        var_117 = wp::extract(var_42, var_116);
        // if yj >= grid.length_y - eps:                                                      <L 184>
        var_118 = &((var_grid).length_y);
        var_120 = wp::load(var_118);
        var_119 = wp::sub(var_120, var_70);
        var_121 = (var_66 >= var_119);
        if (var_121) {
            // a_n = -acc[1]                                                                  <L 185>
            var_123 = wp::extract(var_42, var_122);
            var_124 = wp::neg(var_123);
        }
        var_125 = wp::where(var_121, var_124, var_117);
        // v_old = wp.vec2(v_old[0], 0.0)                                                     <L 186>
        var_127 = wp::extract(var_108, var_126);
        var_129 = wp::vec_t<2, wp::float32>(var_127, var_128);
        // v_t = v_new[0]                                                                     <L 187>
        var_131 = wp::extract(var_109, var_130);
        // if a_n < 0.0:                                                                      <L 188>
        var_133 = (var_125 < var_132);
        if (var_133) {
            // dv = wall_friction * (-a_n) * dt                                               <L 189>
            var_134 = wp::neg(var_125);
            var_135 = wp::mul(var_wall_friction, var_134);
            var_136 = wp::mul(var_135, var_dt);
            // v_t = wp.sign(v_t) * wp.max(wp.abs(v_t) - dv, 0.0)                             <L 190>
            var_137 = wp::sign(var_131);
            var_138 = wp::abs(var_131);
            var_139 = wp::sub(var_138, var_136);
            var_141 = wp::max(var_139, var_140);
            var_142 = wp::mul(var_137, var_141);
        }
        var_143 = wp::where(var_133, var_142, var_131);
        var_144 = wp::where(var_133, var_136, var_98);
        // v_new = wp.vec2(v_t, 0.0)                                                          <L 191>
        var_146 = wp::vec_t<2, wp::float32>(var_143, var_145);
    }
    var_147 = wp::where(var_110, var_129, var_108);
    var_148 = wp::where(var_110, var_146, var_109);
    var_149 = wp::where(var_110, var_125, var_87);
    var_150 = wp::where(var_110, var_143, var_105);
    var_151 = wp::where(var_110, var_144, var_98);
    // grid_v_old[idx] = v_old                                                                <L 192>
    wp::array_store(var_grid_v_old, var_0, var_147);
    // grid_v[idx] = v_new                                                                    <L 193>
    wp::array_store(var_grid_v, var_0, var_148);
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void grid_update_2509da30_cpu_forward_tasks(
    wp::launch_bounds_t<1> *dim,
    wp_args_grid_update_2509da30 *_wp_args)
{
    for (size_t task_index = 0; task_index < dim->size; ++task_index)
    {
        grid_update_2509da30_cpu_kernel_forward<wp_linear_contiguous>(*dim, task_index, _wp_args);
    }
}

static WP_FORCEINLINE void grid_update_2509da30_cpu_forward_dispatch(
    wp::launch_bounds_t<1> *dim,
    wp_args_grid_update_2509da30 *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    const bool wp_linear_contiguous = dim->coord_mult == 1 && ((_wp_args->grid_m.strides[0] == (int)sizeof(wp::float32)) & (_wp_args->grid_mv.strides[0] == (int)sizeof(wp::vec_t<2, wp::float32>)) & (_wp_args->grid_f.strides[0] == (int)sizeof(wp::vec_t<2, wp::float32>)) & (_wp_args->grid_v_old.strides[0] == (int)sizeof(wp::vec_t<2, wp::float32>)) & (_wp_args->grid_v.strides[0] == (int)sizeof(wp::vec_t<2, wp::float32>)));
    if (wp_linear_contiguous)
        grid_update_2509da30_cpu_forward_tasks<true>(dim, _wp_args);
    else
        grid_update_2509da30_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void grid_update_2509da30_cpu_forward(
    wp::launch_bounds_t<1> *dim,
    wp_args_grid_update_2509da30 *_wp_args)
{
    grid_update_2509da30_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

struct wp_args_p2g_783e4eea {
    GridSpec_51e05df9 grid;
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
static void p2g_783e4eea_cpu_kernel_forward(
    wp::launch_bounds_t<1> dim,
    size_t task_index,
    wp_args_p2g_783e4eea *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;
    wp_args_p2g_783e4eea wp_contiguous_args;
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
    GridSpec_51e05df9 var_grid = _wp_args->grid;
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
    wp::int32* var_1;
    wp::int32 var_2;
    wp::int32 var_3;
    SceneParams_cc0d9e86* var_4;
    wp::vec_t<2, wp::float32>* var_5;
    wp::vec_t<2, wp::float32> var_6;
    wp::vec_t<2, wp::float32> var_7;
    wp::vec_t<2, wp::float32>* var_8;
    wp::vec_t<2, wp::float32> var_9;
    wp::vec_t<2, wp::float32> var_10;
    const wp::int32 var_11 = 0;
    wp::float32 var_12;
    wp::int32* var_13;
    wp::vec_t<4, wp::float32> var_14;
    wp::int32 var_15;
    const wp::int32 var_16 = 1;
    wp::float32 var_17;
    wp::int32* var_18;
    wp::vec_t<4, wp::float32> var_19;
    wp::int32 var_20;
    const wp::int32 var_21 = 0;
    wp::float32 var_22;
    wp::int32* var_23;
    wp::vec_t<3, wp::float32> var_24;
    wp::int32 var_25;
    const wp::int32 var_26 = 1;
    wp::float32 var_27;
    wp::int32* var_28;
    wp::vec_t<3, wp::float32> var_29;
    wp::int32 var_30;
    const wp::int32 var_31 = 0;
    wp::float32 var_32;
    wp::int32 var_33;
    const wp::int32 var_34 = 0;
    wp::float32 var_35;
    wp::int32 var_36;
    wp::vec_t<4, wp::float32>* var_37;
    const wp::int32 var_38 = 0;
    wp::float32 var_39;
    wp::vec_t<4, wp::float32> var_40;
    wp::vec_t<4, wp::float32>* var_41;
    const wp::int32 var_42 = 2;
    wp::float32 var_43;
    wp::vec_t<4, wp::float32> var_44;
    wp::vec_t<4, wp::float32>* var_45;
    const wp::int32 var_46 = 2;
    wp::float32 var_47;
    wp::vec_t<4, wp::float32> var_48;
    wp::vec_t<4, wp::float32>* var_49;
    const wp::int32 var_50 = 1;
    wp::float32 var_51;
    wp::vec_t<4, wp::float32> var_52;
    wp::mat_t<2, 2, wp::float32> var_53;
    wp::float32* var_54;
    wp::float32 var_55;
    wp::float32 var_56;
    wp::float32* var_57;
    wp::float32 var_58;
    wp::float32 var_59;
    wp::int32* var_60;
    wp::int32 var_61;
    wp::int32 var_62;
    wp::range_t var_63;
    wp::int32 var_64;
    wp::range_t var_65;
    wp::int32 var_66;
    const wp::int32 var_67 = 1;
    wp::int32 var_68;
    wp::float32 var_69;
    const wp::int32 var_70 = 1;
    wp::int32 var_71;
    wp::float32 var_72;
    wp::float32 var_73;
    wp::float32 var_74;
    const wp::int32 var_75 = 1;
    wp::int32 var_76;
    wp::float32 var_77;
    wp::float32 var_78;
    const wp::int32 var_79 = 1;
    wp::int32 var_80;
    wp::float32 var_81;
    wp::float32 var_82;
    wp::float32 var_83;
    wp::vec_t<2, wp::float32> var_84;
    wp::float32* var_85;
    wp::vec_t<2, wp::float32> var_86;
    wp::float32 var_87;
    wp::int32 var_88;
    wp::int32* var_89;
    wp::int32 var_90;
    wp::int32 var_91;
    wp::float32 var_92;
    wp::int32 var_93;
    wp::int32* var_94;
    wp::int32 var_95;
    wp::int32 var_96;
    wp::float32 var_97;
    wp::vec_t<2, wp::float32> var_98;
    wp::float32* var_99;
    wp::vec_t<2, wp::float32> var_100;
    wp::float32 var_101;
    wp::int32 var_102;
    wp::int32 var_103;
    wp::int32 var_104;
    wp::float32 var_105;
    wp::float32 var_106;
    wp::float32 var_107;
    wp::vec_t<2, wp::float32>* var_108;
    wp::mat_t<2, 2, wp::float32>* var_109;
    wp::vec_t<2, wp::float32>* var_110;
    wp::vec_t<2, wp::float32> var_111;
    wp::vec_t<2, wp::float32> var_112;
    wp::vec_t<2, wp::float32> var_113;
    wp::mat_t<2, 2, wp::float32> var_114;
    wp::vec_t<2, wp::float32> var_115;
    wp::vec_t<2, wp::float32> var_116;
    wp::vec_t<2, wp::float32> var_117;
    wp::vec_t<2, wp::float32> var_118;
    const wp::int32 var_119 = 1;
    bool var_120;
    wp::float32 var_121;
    wp::vec_t<2, wp::float32> var_122;
    wp::vec_t<2, wp::float32> var_123;
    wp::float32 var_124;
    wp::vec_t<2, wp::float32> var_125;
    wp::vec_t<2, wp::float32> var_126;
    wp::vec_t<2, wp::float32> var_127;
    //---------
    // forward
    // def p2g(                                                                               <L 90>
    // p = wp.tid()                                                                           <L 107>
    var_0 = builtin_tid1d();
    // s = scene_of[p]                                                                        <L 108>
    var_1 = wp::address(var_scene_of, var_0);
    var_3 = wp::load(var_1);
    var_2 = wp::copy(var_3);
    // g = scenes[s].gravity * gravity_scale                                                  <L 109>
    var_4 = wp::address(var_scenes, var_2);
    var_5 = &(((*wp::address(var_scenes, var_2))).gravity);
    var_7 = wp::load(var_5);
    var_6 = wp::mul(var_7, var_gravity_scale);
    // fx = grid_coord(x[p], grid)                                                            <L 110>
    var_8 = wp::address(var_x, var_0);
    var_10 = wp::load(var_8);
    var_9 = grid_coord_0(var_10, var_grid);
    // wx = shape_weights(fx[0], grid.shape)                                                  <L 111>
    var_12 = wp::extract(var_9, var_11);
    var_13 = &((var_grid).shape);
    var_15 = wp::load(var_13);
    var_14 = shape_weights_0(var_12, var_15);
    // wy = shape_weights(fx[1], grid.shape)                                                  <L 112>
    var_17 = wp::extract(var_9, var_16);
    var_18 = &((var_grid).shape);
    var_20 = wp::load(var_18);
    var_19 = shape_weights_0(var_17, var_20);
    // gx = shape_grads(fx[0], grid.shape)                                                    <L 113>
    var_22 = wp::extract(var_9, var_21);
    var_23 = &((var_grid).shape);
    var_25 = wp::load(var_23);
    var_24 = shape_grads_0(var_22, var_25);
    // gy = shape_grads(fx[1], grid.shape)                                                    <L 114>
    var_27 = wp::extract(var_9, var_26);
    var_28 = &((var_grid).shape);
    var_30 = wp::load(var_28);
    var_29 = shape_grads_0(var_27, var_30);
    // bx = int(wx[0])                                                                        <L 115>
    var_32 = wp::extract(var_14, var_31);
    var_33 = wp::int(var_32);
    // by = int(wy[0])                                                                        <L 116>
    var_35 = wp::extract(var_19, var_34);
    var_36 = wp::int(var_35);
    // sig = wp.mat22(stress[p][0], stress[p][2], stress[p][2], stress[p][1])                 <L 117>
    var_37 = wp::address(var_stress, var_0);
    var_40 = wp::load(var_37);
    var_39 = wp::extract(var_40, var_38);
    var_41 = wp::address(var_stress, var_0);
    var_44 = wp::load(var_41);
    var_43 = wp::extract(var_44, var_42);
    var_45 = wp::address(var_stress, var_0);
    var_48 = wp::load(var_45);
    var_47 = wp::extract(var_48, var_46);
    var_49 = wp::address(var_stress, var_0);
    var_52 = wp::load(var_49);
    var_51 = wp::extract(var_52, var_50);
    var_53 = wp::mat_t<2, 2, wp::float32>(var_39, var_43, var_47, var_51);
    // mp = mass[p]                                                                           <L 118>
    var_54 = wp::address(var_mass, var_0);
    var_56 = wp::load(var_54);
    var_55 = wp::copy(var_56);
    // vol = volume[p]                                                                        <L 119>
    var_57 = wp::address(var_volume, var_0);
    var_59 = wp::load(var_57);
    var_58 = wp::copy(var_59);
    // n = support(grid.shape)                                                                <L 120>
    var_60 = &((var_grid).shape);
    var_62 = wp::load(var_60);
    var_61 = support_0(var_62);
    // for a in range(n):                                                                     <L 121>
    var_63 = wp::range(var_61);
    start_for_0:;
        if (iter_cmp(var_63) == 0) goto end_for_0;
        var_64 = wp::iter_next(var_63);
        // for b in range(n):                                                                 <L 122>
        var_65 = wp::range(var_61);
        start_for_2:;
            if (iter_cmp(var_65) == 0) goto end_for_2;
            var_66 = wp::iter_next(var_65);
            // w = wx[a + 1] * wy[b + 1]                                                      <L 123>
            var_68 = wp::add(var_64, var_67);
            var_69 = wp::extract(var_14, var_68);
            var_71 = wp::add(var_66, var_70);
            var_72 = wp::extract(var_19, var_71);
            var_73 = wp::mul(var_69, var_72);
            // grad = wp.vec2(gx[a] * wy[b + 1], wx[a + 1] * gy[b]) * grid.inv_dx             <L 124>
            var_74 = wp::extract(var_24, var_64);
            var_76 = wp::add(var_66, var_75);
            var_77 = wp::extract(var_19, var_76);
            var_78 = wp::mul(var_74, var_77);
            var_80 = wp::add(var_64, var_79);
            var_81 = wp::extract(var_14, var_80);
            var_82 = wp::extract(var_29, var_66);
            var_83 = wp::mul(var_81, var_82);
            var_84 = wp::vec_t<2, wp::float32>(var_78, var_83);
            var_85 = &((var_grid).inv_dx);
            var_87 = wp::load(var_85);
            var_86 = wp::mul(var_84, var_87);
            // xi = wp.vec2(float(bx + a - grid.pad), float(by + b - grid.pad)) * grid.dx       <L 125>
            var_88 = wp::add(var_33, var_64);
            var_89 = &((var_grid).pad);
            var_91 = wp::load(var_89);
            var_90 = wp::sub(var_88, var_91);
            var_92 = wp::float(var_90);
            var_93 = wp::add(var_36, var_66);
            var_94 = &((var_grid).pad);
            var_96 = wp::load(var_94);
            var_95 = wp::sub(var_93, var_96);
            var_97 = wp::float(var_95);
            var_98 = wp::vec_t<2, wp::float32>(var_92, var_97);
            var_99 = &((var_grid).dx);
            var_101 = wp::load(var_99);
            var_100 = wp::mul(var_98, var_101);
            // idx = node_index(s, bx + a, by + b, grid)                                      <L 126>
            var_102 = wp::add(var_33, var_64);
            var_103 = wp::add(var_36, var_66);
            var_104 = node_index_0(var_2, var_102, var_103, var_grid);
            // wp.atomic_add(grid_m, idx, w * mp)                                             <L 127>
            var_105 = wp::mul(var_73, var_55);
            var_106 = wp::atomic_add(var_grid_m, var_104, var_105);
            // wp.atomic_add(grid_mv, idx, w * mp * (v[p] + affine[p] * (xi - x[p])))         <L 128>
            var_107 = wp::mul(var_73, var_55);
            var_108 = wp::address(var_v, var_0);
            var_109 = wp::address(var_affine, var_0);
            var_110 = wp::address(var_x, var_0);
            var_112 = wp::load(var_110);
            var_111 = wp::sub(var_100, var_112);
            var_114 = wp::load(var_109);
            var_113 = wp::mul(var_114, var_111);
            var_116 = wp::load(var_108);
            var_115 = wp::add(var_116, var_113);
            var_117 = wp::mul(var_107, var_115);
            var_118 = wp::atomic_add(var_grid_mv, var_104, var_117);
            // if with_force == 1:                                                            <L 129>
            var_120 = (var_with_force == var_119);
            if (var_120) {
                // wp.atomic_add(grid_f, idx, -vol * (sig * grad) + w * mp * g)               <L 130>
                var_121 = wp::neg(var_58);
                var_122 = wp::mul(var_53, var_86);
                var_123 = wp::mul(var_121, var_122);
                var_124 = wp::mul(var_73, var_55);
                var_125 = wp::mul(var_124, var_6);
                var_126 = wp::add(var_123, var_125);
                var_127 = wp::atomic_add(var_grid_f, var_104, var_126);
            }
            goto start_for_2;
        end_for_2:;
        goto start_for_0;
    end_for_0:;
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void p2g_783e4eea_cpu_forward_tasks(
    wp::launch_bounds_t<1> *dim,
    wp_args_p2g_783e4eea *_wp_args)
{
    for (size_t task_index = 0; task_index < dim->size; ++task_index)
    {
        p2g_783e4eea_cpu_kernel_forward<wp_linear_contiguous>(*dim, task_index, _wp_args);
    }
}

static WP_FORCEINLINE void p2g_783e4eea_cpu_forward_dispatch(
    wp::launch_bounds_t<1> *dim,
    wp_args_p2g_783e4eea *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    const bool wp_linear_contiguous = dim->coord_mult == 1 && ((_wp_args->scenes.strides[0] == (int)sizeof(SceneParams_cc0d9e86)) & (_wp_args->scene_of.strides[0] == (int)sizeof(wp::int32)) & (_wp_args->x.strides[0] == (int)sizeof(wp::vec_t<2, wp::float32>)) & (_wp_args->v.strides[0] == (int)sizeof(wp::vec_t<2, wp::float32>)) & (_wp_args->affine.strides[0] == (int)sizeof(wp::mat_t<2, 2, wp::float32>)) & (_wp_args->stress.strides[0] == (int)sizeof(wp::vec_t<4, wp::float32>)) & (_wp_args->volume.strides[0] == (int)sizeof(wp::float32)) & (_wp_args->mass.strides[0] == (int)sizeof(wp::float32)) & (_wp_args->grid_m.strides[0] == (int)sizeof(wp::float32)) & (_wp_args->grid_mv.strides[0] == (int)sizeof(wp::vec_t<2, wp::float32>)) & (_wp_args->grid_f.strides[0] == (int)sizeof(wp::vec_t<2, wp::float32>)));
    if (wp_linear_contiguous)
        p2g_783e4eea_cpu_forward_tasks<true>(dim, _wp_args);
    else
        p2g_783e4eea_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void p2g_783e4eea_cpu_forward(
    wp::launch_bounds_t<1> *dim,
    wp_args_p2g_783e4eea *_wp_args)
{
    p2g_783e4eea_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

struct wp_args_stress_and_force_89c10101 {
    GridSpec_51e05df9 grid;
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
static void stress_and_force_89c10101_cpu_kernel_forward(
    wp::launch_bounds_t<1> dim,
    size_t task_index,
    wp_args_stress_and_force_89c10101 *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;
    wp_args_stress_and_force_89c10101 wp_contiguous_args;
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
    GridSpec_51e05df9 var_grid = _wp_args->grid;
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
    wp::int32* var_1;
    wp::int32 var_2;
    wp::int32 var_3;
    wp::vec_t<2, wp::float32>* var_4;
    wp::vec_t<2, wp::float32> var_5;
    wp::vec_t<2, wp::float32> var_6;
    SceneParams_cc0d9e86* var_7;
    SceneParams_cc0d9e86 var_8;
    SceneParams_cc0d9e86 var_9;
    wp::mat_t<2, 2, wp::float32> var_10;
    wp::vec_t<4, wp::float32> var_11;
    wp::vec_t<2, wp::float32>* var_12;
    wp::vec_t<2, wp::float32> var_13;
    wp::vec_t<2, wp::float32> var_14;
    wp::vec_t<2, wp::float32> var_15;
    const wp::int32 var_16 = 0;
    wp::float32 var_17;
    wp::int32* var_18;
    wp::vec_t<4, wp::float32> var_19;
    wp::int32 var_20;
    const wp::int32 var_21 = 1;
    wp::float32 var_22;
    wp::int32* var_23;
    wp::vec_t<4, wp::float32> var_24;
    wp::int32 var_25;
    const wp::int32 var_26 = 0;
    wp::float32 var_27;
    wp::int32* var_28;
    wp::vec_t<3, wp::float32> var_29;
    wp::int32 var_30;
    const wp::int32 var_31 = 1;
    wp::float32 var_32;
    wp::int32* var_33;
    wp::vec_t<3, wp::float32> var_34;
    wp::int32 var_35;
    const wp::int32 var_36 = 0;
    wp::float32 var_37;
    wp::int32 var_38;
    const wp::int32 var_39 = 0;
    wp::float32 var_40;
    wp::int32 var_41;
    const wp::int32 var_42 = 0;
    wp::float32 var_43;
    const wp::int32 var_44 = 2;
    wp::float32 var_45;
    const wp::int32 var_46 = 2;
    wp::float32 var_47;
    const wp::int32 var_48 = 1;
    wp::float32 var_49;
    wp::mat_t<2, 2, wp::float32> var_50;
    wp::float32* var_51;
    wp::float32 var_52;
    wp::float32 var_53;
    wp::float32* var_54;
    wp::float32 var_55;
    wp::float32 var_56;
    wp::int32* var_57;
    wp::int32 var_58;
    wp::int32 var_59;
    wp::range_t var_60;
    wp::int32 var_61;
    wp::range_t var_62;
    wp::int32 var_63;
    const wp::int32 var_64 = 1;
    wp::int32 var_65;
    wp::float32 var_66;
    const wp::int32 var_67 = 1;
    wp::int32 var_68;
    wp::float32 var_69;
    wp::float32 var_70;
    wp::float32 var_71;
    const wp::int32 var_72 = 1;
    wp::int32 var_73;
    wp::float32 var_74;
    wp::float32 var_75;
    const wp::int32 var_76 = 1;
    wp::int32 var_77;
    wp::float32 var_78;
    wp::float32 var_79;
    wp::float32 var_80;
    wp::vec_t<2, wp::float32> var_81;
    wp::float32* var_82;
    wp::vec_t<2, wp::float32> var_83;
    wp::float32 var_84;
    wp::int32 var_85;
    wp::int32 var_86;
    wp::int32 var_87;
    wp::float32 var_88;
    wp::vec_t<2, wp::float32> var_89;
    wp::vec_t<2, wp::float32> var_90;
    wp::float32 var_91;
    wp::vec_t<2, wp::float32> var_92;
    wp::vec_t<2, wp::float32> var_93;
    wp::vec_t<2, wp::float32> var_94;
    //---------
    // forward
    // def stress_and_force(                                                                  <L 239>
    // p = wp.tid()                                                                           <L 256>
    var_0 = builtin_tid1d();
    // s = scene_of[p]                                                                        <L 257>
    var_1 = wp::address(var_scene_of, var_0);
    var_3 = wp::load(var_1);
    var_2 = wp::copy(var_3);
    // xp = x[p]                                                                              <L 258>
    var_4 = wp::address(var_x, var_0);
    var_6 = wp::load(var_4);
    var_5 = wp::copy(var_6);
    // sp = scenes[s]                                                                         <L 259>
    var_7 = wp::address(var_scenes, var_2);
    var_9 = wp::load(var_7);
    var_8 = wp::copy(var_9);
    // new_sig = constitutive_update(p, velocity_gradient(p, s, xp, grid, grid_v), dt, sp, stress, volume)       <L 260>
    var_10 = velocity_gradient_0(var_0, var_2, var_5, var_grid, var_grid_v);
    var_11 = constitutive_update_0(var_0, var_10, var_dt, var_8, var_stress, var_volume);
    // g = sp.gravity * gravity_scale                                                         <L 261>
    var_12 = &((var_8).gravity);
    var_14 = wp::load(var_12);
    var_13 = wp::mul(var_14, var_gravity_scale);
    // fx = grid_coord(xp, grid)                                                              <L 262>
    var_15 = grid_coord_0(var_5, var_grid);
    // wx = shape_weights(fx[0], grid.shape)                                                  <L 263>
    var_17 = wp::extract(var_15, var_16);
    var_18 = &((var_grid).shape);
    var_20 = wp::load(var_18);
    var_19 = shape_weights_0(var_17, var_20);
    // wy = shape_weights(fx[1], grid.shape)                                                  <L 264>
    var_22 = wp::extract(var_15, var_21);
    var_23 = &((var_grid).shape);
    var_25 = wp::load(var_23);
    var_24 = shape_weights_0(var_22, var_25);
    // gx = shape_grads(fx[0], grid.shape)                                                    <L 265>
    var_27 = wp::extract(var_15, var_26);
    var_28 = &((var_grid).shape);
    var_30 = wp::load(var_28);
    var_29 = shape_grads_0(var_27, var_30);
    // gy = shape_grads(fx[1], grid.shape)                                                    <L 266>
    var_32 = wp::extract(var_15, var_31);
    var_33 = &((var_grid).shape);
    var_35 = wp::load(var_33);
    var_34 = shape_grads_0(var_32, var_35);
    // bx = int(wx[0])                                                                        <L 267>
    var_37 = wp::extract(var_19, var_36);
    var_38 = wp::int(var_37);
    // by = int(wy[0])                                                                        <L 268>
    var_40 = wp::extract(var_24, var_39);
    var_41 = wp::int(var_40);
    // sig = wp.mat22(new_sig[0], new_sig[2], new_sig[2], new_sig[1])                         <L 269>
    var_43 = wp::extract(var_11, var_42);
    var_45 = wp::extract(var_11, var_44);
    var_47 = wp::extract(var_11, var_46);
    var_49 = wp::extract(var_11, var_48);
    var_50 = wp::mat_t<2, 2, wp::float32>(var_43, var_45, var_47, var_49);
    // mp = mass[p]                                                                           <L 270>
    var_51 = wp::address(var_mass, var_0);
    var_53 = wp::load(var_51);
    var_52 = wp::copy(var_53);
    // vol = volume[p]                                                                        <L 271>
    var_54 = wp::address(var_volume, var_0);
    var_56 = wp::load(var_54);
    var_55 = wp::copy(var_56);
    // n = support(grid.shape)                                                                <L 272>
    var_57 = &((var_grid).shape);
    var_59 = wp::load(var_57);
    var_58 = support_0(var_59);
    // for a in range(n):                                                                     <L 273>
    var_60 = wp::range(var_58);
    start_for_0:;
        if (iter_cmp(var_60) == 0) goto end_for_0;
        var_61 = wp::iter_next(var_60);
        // for b in range(n):                                                                 <L 274>
        var_62 = wp::range(var_58);
        start_for_2:;
            if (iter_cmp(var_62) == 0) goto end_for_2;
            var_63 = wp::iter_next(var_62);
            // w = wx[a + 1] * wy[b + 1]                                                      <L 275>
            var_65 = wp::add(var_61, var_64);
            var_66 = wp::extract(var_19, var_65);
            var_68 = wp::add(var_63, var_67);
            var_69 = wp::extract(var_24, var_68);
            var_70 = wp::mul(var_66, var_69);
            // grad = wp.vec2(gx[a] * wy[b + 1], wx[a + 1] * gy[b]) * grid.inv_dx             <L 276>
            var_71 = wp::extract(var_29, var_61);
            var_73 = wp::add(var_63, var_72);
            var_74 = wp::extract(var_24, var_73);
            var_75 = wp::mul(var_71, var_74);
            var_77 = wp::add(var_61, var_76);
            var_78 = wp::extract(var_19, var_77);
            var_79 = wp::extract(var_34, var_63);
            var_80 = wp::mul(var_78, var_79);
            var_81 = wp::vec_t<2, wp::float32>(var_75, var_80);
            var_82 = &((var_grid).inv_dx);
            var_84 = wp::load(var_82);
            var_83 = wp::mul(var_81, var_84);
            // wp.atomic_add(grid_f, node_index(s, bx + a, by + b, grid), -vol * (sig * grad) + w * mp * g)       <L 277>
            var_85 = wp::add(var_38, var_61);
            var_86 = wp::add(var_41, var_63);
            var_87 = node_index_0(var_2, var_85, var_86, var_grid);
            var_88 = wp::neg(var_55);
            var_89 = wp::mul(var_50, var_83);
            var_90 = wp::mul(var_88, var_89);
            var_91 = wp::mul(var_70, var_52);
            var_92 = wp::mul(var_91, var_13);
            var_93 = wp::add(var_90, var_92);
            var_94 = wp::atomic_add(var_grid_f, var_87, var_93);
            goto start_for_2;
        end_for_2:;
        goto start_for_0;
    end_for_0:;
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void stress_and_force_89c10101_cpu_forward_tasks(
    wp::launch_bounds_t<1> *dim,
    wp_args_stress_and_force_89c10101 *_wp_args)
{
    for (size_t task_index = 0; task_index < dim->size; ++task_index)
    {
        stress_and_force_89c10101_cpu_kernel_forward<wp_linear_contiguous>(*dim, task_index, _wp_args);
    }
}

static WP_FORCEINLINE void stress_and_force_89c10101_cpu_forward_dispatch(
    wp::launch_bounds_t<1> *dim,
    wp_args_stress_and_force_89c10101 *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    const bool wp_linear_contiguous = dim->coord_mult == 1 && ((_wp_args->scenes.strides[0] == (int)sizeof(SceneParams_cc0d9e86)) & (_wp_args->scene_of.strides[0] == (int)sizeof(wp::int32)) & (_wp_args->grid_v.strides[0] == (int)sizeof(wp::vec_t<2, wp::float32>)) & (_wp_args->x.strides[0] == (int)sizeof(wp::vec_t<2, wp::float32>)) & (_wp_args->stress.strides[0] == (int)sizeof(wp::vec_t<4, wp::float32>)) & (_wp_args->volume.strides[0] == (int)sizeof(wp::float32)) & (_wp_args->mass.strides[0] == (int)sizeof(wp::float32)) & (_wp_args->grid_f.strides[0] == (int)sizeof(wp::vec_t<2, wp::float32>)));
    if (wp_linear_contiguous)
        stress_and_force_89c10101_cpu_forward_tasks<true>(dim, _wp_args);
    else
        stress_and_force_89c10101_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void stress_and_force_89c10101_cpu_forward(
    wp::launch_bounds_t<1> *dim,
    wp_args_stress_and_force_89c10101 *_wp_args)
{
    stress_and_force_89c10101_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

struct wp_args_g2p_c6024858 {
    GridSpec_51e05df9 grid;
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
static void g2p_c6024858_cpu_kernel_forward(
    wp::launch_bounds_t<1> dim,
    size_t task_index,
    wp_args_g2p_c6024858 *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;
    wp_args_g2p_c6024858 wp_contiguous_args;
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
    GridSpec_51e05df9 var_grid = _wp_args->grid;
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
    wp::int32* var_1;
    wp::int32 var_2;
    wp::int32 var_3;
    wp::vec_t<2, wp::float32>* var_4;
    wp::vec_t<2, wp::float32> var_5;
    wp::vec_t<2, wp::float32> var_6;
    wp::vec_t<2, wp::float32> var_7;
    const wp::int32 var_8 = 0;
    wp::float32 var_9;
    wp::int32* var_10;
    wp::vec_t<4, wp::float32> var_11;
    wp::int32 var_12;
    const wp::int32 var_13 = 1;
    wp::float32 var_14;
    wp::int32* var_15;
    wp::vec_t<4, wp::float32> var_16;
    wp::int32 var_17;
    const wp::int32 var_18 = 0;
    wp::float32 var_19;
    wp::int32* var_20;
    wp::vec_t<3, wp::float32> var_21;
    wp::int32 var_22;
    const wp::int32 var_23 = 1;
    wp::float32 var_24;
    wp::int32* var_25;
    wp::vec_t<3, wp::float32> var_26;
    wp::int32 var_27;
    const wp::int32 var_28 = 0;
    wp::float32 var_29;
    wp::int32 var_30;
    const wp::int32 var_31 = 0;
    wp::float32 var_32;
    wp::int32 var_33;
    const wp::float32 var_34 = 0.0;
    const wp::float32 var_35 = 0.0;
    wp::vec_t<2, wp::float32> var_36;
    const wp::float32 var_37 = 0.0;
    const wp::float32 var_38 = 0.0;
    wp::vec_t<2, wp::float32> var_39;
    const wp::float32 var_40 = 0.0;
    const wp::float32 var_41 = 0.0;
    const wp::float32 var_42 = 0.0;
    const wp::float32 var_43 = 0.0;
    wp::mat_t<2, 2, wp::float32> var_44;
    const wp::float32 var_45 = 0.0;
    const wp::float32 var_46 = 0.0;
    const wp::float32 var_47 = 0.0;
    const wp::float32 var_48 = 0.0;
    wp::mat_t<2, 2, wp::float32> var_49;
    wp::int32* var_50;
    wp::int32 var_51;
    wp::int32 var_52;
    wp::range_t var_53;
    wp::int32 var_54;
    wp::range_t var_55;
    wp::int32 var_56;
    const wp::int32 var_57 = 1;
    wp::int32 var_58;
    wp::float32 var_59;
    const wp::int32 var_60 = 1;
    wp::int32 var_61;
    wp::float32 var_62;
    wp::float32 var_63;
    wp::float32 var_64;
    const wp::int32 var_65 = 1;
    wp::int32 var_66;
    wp::float32 var_67;
    wp::float32 var_68;
    const wp::int32 var_69 = 1;
    wp::int32 var_70;
    wp::float32 var_71;
    wp::float32 var_72;
    wp::float32 var_73;
    wp::vec_t<2, wp::float32> var_74;
    wp::float32* var_75;
    wp::vec_t<2, wp::float32> var_76;
    wp::float32 var_77;
    wp::int32 var_78;
    wp::int32 var_79;
    wp::int32 var_80;
    wp::vec_t<2, wp::float32>* var_81;
    wp::vec_t<2, wp::float32> var_82;
    wp::vec_t<2, wp::float32> var_83;
    wp::int32 var_84;
    wp::int32* var_85;
    wp::int32 var_86;
    wp::int32 var_87;
    wp::float32 var_88;
    wp::int32 var_89;
    wp::int32* var_90;
    wp::int32 var_91;
    wp::int32 var_92;
    wp::float32 var_93;
    wp::vec_t<2, wp::float32> var_94;
    wp::float32* var_95;
    wp::vec_t<2, wp::float32> var_96;
    wp::float32 var_97;
    wp::vec_t<2, wp::float32> var_98;
    wp::vec_t<2, wp::float32> var_99;
    wp::vec_t<2, wp::float32>* var_100;
    wp::vec_t<2, wp::float32> var_101;
    wp::vec_t<2, wp::float32> var_102;
    wp::vec_t<2, wp::float32> var_103;
    wp::vec_t<2, wp::float32> var_104;
    wp::mat_t<2, 2, wp::float32> var_105;
    wp::mat_t<2, 2, wp::float32> var_106;
    wp::vec_t<2, wp::float32> var_107;
    wp::mat_t<2, 2, wp::float32> var_108;
    wp::mat_t<2, 2, wp::float32> var_109;
    wp::mat_t<2, 2, wp::float32> var_110;
    const wp::int32 var_111 = 1;
    bool var_112;
    const wp::float32 var_113 = 4.0;
    wp::float32* var_114;
    wp::float32 var_115;
    wp::float32 var_116;
    wp::float32* var_117;
    wp::float32 var_118;
    wp::float32 var_119;
    wp::int32* var_120;
    const wp::int32 var_121 = 0;
    bool var_122;
    wp::int32 var_123;
    const wp::float32 var_124 = 3.0;
    wp::float32* var_125;
    wp::float32 var_126;
    wp::float32 var_127;
    wp::float32* var_128;
    wp::float32 var_129;
    wp::float32 var_130;
    wp::float32 var_131;
    wp::mat_t<2, 2, wp::float32> var_132;
    wp::vec_t<2, wp::float32>* var_133;
    wp::vec_t<2, wp::float32> var_134;
    wp::vec_t<2, wp::float32> var_135;
    wp::vec_t<2, wp::float32> var_136;
    const wp::float32 var_137 = 1.0;
    wp::float32 var_138;
    wp::vec_t<2, wp::float32> var_139;
    wp::vec_t<2, wp::float32> var_140;
    wp::vec_t<2, wp::float32> var_141;
    wp::vec_t<2, wp::float32> var_142;
    wp::vec_t<4, wp::float32>* var_143;
    wp::vec_t<4, wp::float32> var_144;
    wp::vec_t<4, wp::float32> var_145;
    const wp::int32 var_146 = 1;
    bool var_147;
    SceneParams_cc0d9e86* var_148;
    wp::vec_t<4, wp::float32> var_149;
    SceneParams_cc0d9e86 var_150;
    wp::vec_t<4, wp::float32> var_151;
    bool var_152;
    const wp::int32 var_153 = 0;
    wp::float32 var_154;
    bool var_155;
    const wp::int32 var_156 = 1;
    wp::float32 var_157;
    bool var_158;
    const wp::int32 var_159 = 0;
    wp::float32 var_160;
    bool var_161;
    const wp::int32 var_162 = 1;
    wp::float32 var_163;
    bool var_164;
    bool var_165;
    const wp::int32 var_166 = 0;
    wp::float32 var_167;
    const wp::float32 var_168 = 0.0;
    bool var_169;
    const wp::int32 var_170 = 0;
    wp::float32 var_171;
    wp::float32* var_172;
    bool var_173;
    wp::float32 var_174;
    const wp::int32 var_175 = 1;
    wp::float32 var_176;
    const wp::float32 var_177 = 0.0;
    bool var_178;
    const wp::int32 var_179 = 1;
    wp::float32 var_180;
    wp::float32* var_181;
    bool var_182;
    wp::float32 var_183;
    bool var_184;
    bool var_185;
    const wp::int32 var_186 = 0;
    wp::int32 var_187;
    //---------
    // forward
    // def g2p(                                                                               <L 281>
    // p = wp.tid()                                                                           <L 299>
    var_0 = builtin_tid1d();
    // s = scene_of[p]                                                                        <L 300>
    var_1 = wp::address(var_scene_of, var_0);
    var_3 = wp::load(var_1);
    var_2 = wp::copy(var_3);
    // xp = x[p]                                                                              <L 301>
    var_4 = wp::address(var_x, var_0);
    var_6 = wp::load(var_4);
    var_5 = wp::copy(var_6);
    // fx = grid_coord(xp, grid)                                                              <L 302>
    var_7 = grid_coord_0(var_5, var_grid);
    // wx = shape_weights(fx[0], grid.shape)                                                  <L 303>
    var_9 = wp::extract(var_7, var_8);
    var_10 = &((var_grid).shape);
    var_12 = wp::load(var_10);
    var_11 = shape_weights_0(var_9, var_12);
    // wy = shape_weights(fx[1], grid.shape)                                                  <L 304>
    var_14 = wp::extract(var_7, var_13);
    var_15 = &((var_grid).shape);
    var_17 = wp::load(var_15);
    var_16 = shape_weights_0(var_14, var_17);
    // gx = shape_grads(fx[0], grid.shape)                                                    <L 305>
    var_19 = wp::extract(var_7, var_18);
    var_20 = &((var_grid).shape);
    var_22 = wp::load(var_20);
    var_21 = shape_grads_0(var_19, var_22);
    // gy = shape_grads(fx[1], grid.shape)                                                    <L 306>
    var_24 = wp::extract(var_7, var_23);
    var_25 = &((var_grid).shape);
    var_27 = wp::load(var_25);
    var_26 = shape_grads_0(var_24, var_27);
    // bx = int(wx[0])                                                                        <L 307>
    var_29 = wp::extract(var_11, var_28);
    var_30 = wp::int(var_29);
    // by = int(wy[0])                                                                        <L 308>
    var_32 = wp::extract(var_16, var_31);
    var_33 = wp::int(var_32);
    // v_pic = wp.vec2(0.0, 0.0)                                                              <L 309>
    var_36 = wp::vec_t<2, wp::float32>(var_34, var_35);
    // dv = wp.vec2(0.0, 0.0)                                                                 <L 310>
    var_39 = wp::vec_t<2, wp::float32>(var_37, var_38);
    // vel_grad = wp.mat22(0.0, 0.0, 0.0, 0.0)                                                <L 311>
    var_44 = wp::mat_t<2, 2, wp::float32>(var_40, var_41, var_42, var_43);
    // b_mat = wp.mat22(0.0, 0.0, 0.0, 0.0)                                                   <L 312>
    var_49 = wp::mat_t<2, 2, wp::float32>(var_45, var_46, var_47, var_48);
    // n = support(grid.shape)                                                                <L 313>
    var_50 = &((var_grid).shape);
    var_52 = wp::load(var_50);
    var_51 = support_0(var_52);
    // for a in range(n):                                                                     <L 314>
    var_53 = wp::range(var_51);
    start_for_0:;
        if (iter_cmp(var_53) == 0) goto end_for_0;
        var_54 = wp::iter_next(var_53);
        // for b in range(n):                                                                 <L 315>
        var_55 = wp::range(var_51);
        start_for_2:;
            if (iter_cmp(var_55) == 0) goto end_for_2;
            var_56 = wp::iter_next(var_55);
            // w = wx[a + 1] * wy[b + 1]                                                      <L 316>
            var_58 = wp::add(var_54, var_57);
            var_59 = wp::extract(var_11, var_58);
            var_61 = wp::add(var_56, var_60);
            var_62 = wp::extract(var_16, var_61);
            var_63 = wp::mul(var_59, var_62);
            // grad = wp.vec2(gx[a] * wy[b + 1], wx[a + 1] * gy[b]) * grid.inv_dx             <L 317>
            var_64 = wp::extract(var_21, var_54);
            var_66 = wp::add(var_56, var_65);
            var_67 = wp::extract(var_16, var_66);
            var_68 = wp::mul(var_64, var_67);
            var_70 = wp::add(var_54, var_69);
            var_71 = wp::extract(var_11, var_70);
            var_72 = wp::extract(var_26, var_56);
            var_73 = wp::mul(var_71, var_72);
            var_74 = wp::vec_t<2, wp::float32>(var_68, var_73);
            var_75 = &((var_grid).inv_dx);
            var_77 = wp::load(var_75);
            var_76 = wp::mul(var_74, var_77);
            // idx = node_index(s, bx + a, by + b, grid)                                      <L 318>
            var_78 = wp::add(var_30, var_54);
            var_79 = wp::add(var_33, var_56);
            var_80 = node_index_0(var_2, var_78, var_79, var_grid);
            // vi = grid_v[idx]                                                               <L 319>
            var_81 = wp::address(var_grid_v, var_80);
            var_83 = wp::load(var_81);
            var_82 = wp::copy(var_83);
            // xi = wp.vec2(float(bx + a - grid.pad), float(by + b - grid.pad)) * grid.dx       <L 320>
            var_84 = wp::add(var_30, var_54);
            var_85 = &((var_grid).pad);
            var_87 = wp::load(var_85);
            var_86 = wp::sub(var_84, var_87);
            var_88 = wp::float(var_86);
            var_89 = wp::add(var_33, var_56);
            var_90 = &((var_grid).pad);
            var_92 = wp::load(var_90);
            var_91 = wp::sub(var_89, var_92);
            var_93 = wp::float(var_91);
            var_94 = wp::vec_t<2, wp::float32>(var_88, var_93);
            var_95 = &((var_grid).dx);
            var_97 = wp::load(var_95);
            var_96 = wp::mul(var_94, var_97);
            // v_pic = v_pic + w * vi                                                         <L 321>
            var_98 = wp::mul(var_63, var_82);
            var_99 = wp::add(var_36, var_98);
            // dv = dv + w * (vi - grid_v_old[idx])                                           <L 322>
            var_100 = wp::address(var_grid_v_old, var_80);
            var_102 = wp::load(var_100);
            var_101 = wp::sub(var_82, var_102);
            var_103 = wp::mul(var_63, var_101);
            var_104 = wp::add(var_39, var_103);
            // vel_grad = vel_grad + wp.outer(vi, grad)                                       <L 323>
            var_105 = wp::outer(var_82, var_76);
            var_106 = wp::add(var_44, var_105);
            // b_mat = b_mat + w * wp.outer(vi, xi - xp)                                      <L 324>
            var_107 = wp::sub(var_96, var_5);
            var_108 = wp::outer(var_82, var_107);
            var_109 = wp::mul(var_63, var_108);
            var_110 = wp::add(var_49, var_109);
            wp::assign(var_36, var_99);
            wp::assign(var_39, var_104);
            wp::assign(var_44, var_106);
            wp::assign(var_49, var_110);
            goto start_for_2;
        end_for_2:;
        goto start_for_0;
    end_for_0:;
    // if apic == 1:                                                                          <L 325>
    var_112 = (var_apic == var_111);
    if (var_112) {
        // d_inv = 4.0 * grid.inv_dx * grid.inv_dx                                            <L 327>
        var_114 = &((var_grid).inv_dx);
        var_116 = wp::load(var_114);
        var_115 = wp::mul(var_113, var_116);
        var_117 = &((var_grid).inv_dx);
        var_119 = wp::load(var_117);
        var_118 = wp::mul(var_115, var_119);
        // if grid.shape == LINEAR:                                                           <L 328>
        var_120 = &((var_grid).shape);
        var_123 = wp::load(var_120);
        var_122 = (var_123 == var_121);
        if (var_122) {
            // d_inv = 3.0 * grid.inv_dx * grid.inv_dx                                        <L 329>
            var_125 = &((var_grid).inv_dx);
            var_127 = wp::load(var_125);
            var_126 = wp::mul(var_124, var_127);
            var_128 = &((var_grid).inv_dx);
            var_130 = wp::load(var_128);
            var_129 = wp::mul(var_126, var_130);
        }
        var_131 = wp::where(var_122, var_129, var_118);
        // affine[p] = b_mat * d_inv                                                          <L 330>
        var_132 = wp::mul(var_49, var_131);
        wp::array_store(var_affine, var_0, var_132);
        // v[p] = v_pic                                                                       <L 331>
        wp::array_store(var_v, var_0, var_36);
    }
    if (!var_112) {
        // v[p] = flip_ratio * (v[p] + dv) + (1.0 - flip_ratio) * v_pic                       <L 333>
        var_133 = wp::address(var_v, var_0);
        var_135 = wp::load(var_133);
        var_134 = wp::add(var_135, var_39);
        var_136 = wp::mul(var_flip_ratio, var_134);
        var_138 = wp::sub(var_137, var_flip_ratio);
        var_139 = wp::mul(var_138, var_36);
        var_140 = wp::add(var_136, var_139);
        wp::array_store(var_v, var_0, var_140);
    }
    // x_new = xp + dt * v_pic                                                                <L 334>
    var_141 = wp::mul(var_dt, var_36);
    var_142 = wp::add(var_5, var_141);
    // x[p] = x_new                                                                           <L 335>
    wp::array_store(var_x, var_0, var_142);
    // new_sig = stress[p]                                                                    <L 336>
    var_143 = wp::address(var_stress, var_0);
    var_145 = wp::load(var_143);
    var_144 = wp::copy(var_145);
    // if with_stress == 1:                                                                   <L 337>
    var_147 = (var_with_stress == var_146);
    if (var_147) {
        // new_sig = constitutive_update(p, vel_grad, dt, scenes[s], stress, volume)          <L 338>
        var_148 = wp::address(var_scenes, var_2);
        var_150 = wp::load(var_148);
        var_149 = constitutive_update_0(var_0, var_44, var_dt, var_150, var_stress, var_volume);
    }
    var_151 = wp::where(var_147, var_149, var_144);
    // finite = wp.isfinite(x_new[0]) and wp.isfinite(x_new[1]) and wp.isfinite(new_sig[0]) and wp.isfinite(new_sig[1])       <L 340>
    var_154 = wp::extract(var_142, var_153);
    var_155 = wp::isfinite(var_154);
    var_152 = var_155;
    if (var_152) {
        var_157 = wp::extract(var_142, var_156);
        var_158 = wp::isfinite(var_157);
        var_152 = var_152 && var_158;
    }
    if (var_152) {
        var_160 = wp::extract(var_151, var_159);
        var_161 = wp::isfinite(var_160);
        var_152 = var_152 && var_161;
    }
    if (var_152) {
        var_163 = wp::extract(var_151, var_162);
        var_164 = wp::isfinite(var_163);
        var_152 = var_152 && var_164;
    }
    // inside = x_new[0] >= 0.0 and x_new[0] <= grid.length_x and x_new[1] >= 0.0 and x_new[1] <= grid.length_y       <L 341>
    var_167 = wp::extract(var_142, var_166);
    var_169 = (var_167 >= var_168);
    var_165 = var_169;
    if (var_165) {
        var_171 = wp::extract(var_142, var_170);
        var_172 = &((var_grid).length_x);
        var_174 = wp::load(var_172);
        var_173 = (var_171 <= var_174);
        var_165 = var_165 && var_173;
    }
    if (var_165) {
        var_176 = wp::extract(var_142, var_175);
        var_178 = (var_176 >= var_177);
        var_165 = var_165 && var_178;
    }
    if (var_165) {
        var_180 = wp::extract(var_142, var_179);
        var_181 = &((var_grid).length_y);
        var_183 = wp::load(var_181);
        var_182 = (var_180 <= var_183);
        var_165 = var_165 && var_182;
    }
    // if not (finite and inside):                                                            <L 342>
    var_184 = var_152;
    if (var_184) {
        var_184 = var_184 && var_165;
    }
    var_185 = wp::unot(var_184);
    if (var_185) {
        // wp.atomic_min(bad_particle, 0, p)                                                  <L 343>
        var_187 = wp::atomic_min(var_bad_particle, var_186, var_0);
    }
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void g2p_c6024858_cpu_forward_tasks(
    wp::launch_bounds_t<1> *dim,
    wp_args_g2p_c6024858 *_wp_args)
{
    for (size_t task_index = 0; task_index < dim->size; ++task_index)
    {
        g2p_c6024858_cpu_kernel_forward<wp_linear_contiguous>(*dim, task_index, _wp_args);
    }
}

static WP_FORCEINLINE void g2p_c6024858_cpu_forward_dispatch(
    wp::launch_bounds_t<1> *dim,
    wp_args_g2p_c6024858 *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    const bool wp_linear_contiguous = dim->coord_mult == 1 && ((_wp_args->scenes.strides[0] == (int)sizeof(SceneParams_cc0d9e86)) & (_wp_args->scene_of.strides[0] == (int)sizeof(wp::int32)) & (_wp_args->grid_v_old.strides[0] == (int)sizeof(wp::vec_t<2, wp::float32>)) & (_wp_args->grid_v.strides[0] == (int)sizeof(wp::vec_t<2, wp::float32>)) & (_wp_args->x.strides[0] == (int)sizeof(wp::vec_t<2, wp::float32>)) & (_wp_args->v.strides[0] == (int)sizeof(wp::vec_t<2, wp::float32>)) & (_wp_args->affine.strides[0] == (int)sizeof(wp::mat_t<2, 2, wp::float32>)) & (_wp_args->stress.strides[0] == (int)sizeof(wp::vec_t<4, wp::float32>)) & (_wp_args->volume.strides[0] == (int)sizeof(wp::float32)) & (_wp_args->bad_particle.strides[0] == (int)sizeof(wp::int32)));
    if (wp_linear_contiguous)
        g2p_c6024858_cpu_forward_tasks<true>(dim, _wp_args);
    else
        g2p_c6024858_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void g2p_c6024858_cpu_forward(
    wp::launch_bounds_t<1> *dim,
    wp_args_g2p_c6024858 *_wp_args)
{
    g2p_c6024858_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

