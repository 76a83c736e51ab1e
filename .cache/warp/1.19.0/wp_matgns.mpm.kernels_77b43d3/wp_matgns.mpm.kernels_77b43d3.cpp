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




// /work/main/src/matgns/mpm/kernels.py:97
static wp::vec_t<4, wp::float32> wall_constraint_0(
    wp::vec_t<2, wp::float32> var_v_new,
    wp::vec_t<2, wp::float32> var_v_old,
    wp::vec_t<2, wp::float32> var_acc,
    wp::int32 var_axis,
    wp::float32 var_inward,
    wp::float32 var_dt,
    wp::float32 var_mu,
    wp::int32 var_contact)
{
    //---------
    // primal vars
    const wp::int32 var_0 = 1;
    wp::int32 var_1;
    wp::float32 var_2;
    wp::float32 var_3;
    wp::float32 var_4;
    const wp::int32 var_5 = 1;
    bool var_6;
    wp::float32 var_7;
    wp::float32 var_8;
    const wp::float32 var_9 = 0.0;
    bool var_10;
    wp::float32 var_11;
    wp::float32 var_12;
    wp::float32 var_13;
    wp::float32 var_14;
    wp::float32 var_15;
    wp::float32 var_16;
    const wp::float32 var_17 = 0.0;
    wp::float32 var_18;
    wp::float32 var_19;
    wp::float32 var_20;
    const wp::float32 var_21 = 0.0;
    const wp::float32 var_22 = 0.0;
    const wp::float32 var_23 = 0.0;
    bool var_24;
    wp::float32 var_25;
    wp::float32 var_26;
    wp::float32 var_27;
    wp::float32 var_28;
    wp::float32 var_29;
    const wp::float32 var_30 = 0.0;
    wp::float32 var_31;
    wp::float32 var_32;
    const wp::float32 var_33 = 0.0;
    wp::float32 var_34;
    wp::float32 var_35;
    wp::float32 var_36;
    wp::float32 var_37;
    wp::float32 var_38;
    const wp::int32 var_39 = 0;
    wp::float32 var_40;
    const wp::int32 var_41 = 1;
    wp::float32 var_42;
    const wp::int32 var_43 = 0;
    wp::float32 var_44;
    const wp::int32 var_45 = 1;
    wp::float32 var_46;
    wp::vec_t<4, wp::float32> var_47;
    //---------
    // forward
    // def wall_constraint(v_new: wp.vec2, v_old: wp.vec2, acc: wp.vec2, axis: int, inward: float, dt: float,       <L 98>
    // t_axis = 1 - axis                                                                      <L 107>
    var_1 = wp::sub(var_0, var_axis);
    // vn = inward * v_new[axis]                                                              <L 108>
    var_2 = wp::extract(var_v_new, var_axis);
    var_3 = wp::mul(var_inward, var_2);
    // vt = v_new[t_axis]                                                                     <L 109>
    var_4 = wp::extract(var_v_new, var_1);
    // if contact == BILATERAL:                                                               <L 110>
    var_6 = (var_contact == var_5);
    if (var_6) {
        // a_n = inward * acc[axis]                                                           <L 111>
        var_7 = wp::extract(var_acc, var_axis);
        var_8 = wp::mul(var_inward, var_7);
        // if a_n < 0.0:                                                                      <L 112>
        var_10 = (var_8 < var_9);
        if (var_10) {
            // vt = wp.sign(vt) * wp.max(wp.abs(vt) - mu * (-a_n) * dt, 0.0)                  <L 113>
            var_11 = wp::sign(var_4);
            var_12 = wp::abs(var_4);
            var_13 = wp::neg(var_8);
            var_14 = wp::mul(var_mu, var_13);
            var_15 = wp::mul(var_14, var_dt);
            var_16 = wp::sub(var_12, var_15);
            var_18 = wp::max(var_16, var_17);
            var_19 = wp::mul(var_11, var_18);
        }
        var_20 = wp::where(var_10, var_19, var_4);
        // vn = 0.0                                                                           <L 114>
        // v_old[axis] = 0.0                                                                  <L 115>
        wp::assign_inplace(var_v_old, var_axis, var_22);
    }
    if (!var_6) {
        // elif vn < 0.0:                                                                     <L 116>
        var_24 = (var_3 < var_23);
        if (var_24) {
            // vt = wp.sign(vt) * wp.max(wp.abs(vt) - mu * (-vn), 0.0)                        <L 117>
            var_25 = wp::sign(var_4);
            var_26 = wp::abs(var_4);
            var_27 = wp::neg(var_3);
            var_28 = wp::mul(var_mu, var_27);
            var_29 = wp::sub(var_26, var_28);
            var_31 = wp::max(var_29, var_30);
            var_32 = wp::mul(var_25, var_31);
            // vn = 0.0                                                                       <L 118>
        }
        var_34 = wp::where(var_24, var_33, var_3);
        var_35 = wp::where(var_24, var_32, var_4);
    }
    var_36 = wp::where(var_6, var_21, var_34);
    var_37 = wp::where(var_6, var_20, var_35);
    // v_new[axis] = inward * vn                                                              <L 119>
    var_38 = wp::mul(var_inward, var_36);
    wp::assign_inplace(var_v_new, var_axis, var_38);
    // v_new[t_axis] = vt                                                                     <L 120>
    wp::assign_inplace(var_v_new, var_1, var_37);
    // return wp.vec4(v_new[0], v_new[1], v_old[0], v_old[1])                                 <L 121>
    var_40 = wp::extract(var_v_new, var_39);
    var_42 = wp::extract(var_v_new, var_41);
    var_44 = wp::extract(var_v_old, var_43);
    var_46 = wp::extract(var_v_old, var_45);
    var_47 = wp::vec_t<4, wp::float32>(var_40, var_42, var_44, var_46);
    return var_47;
}


// /work/main/src/matgns/mpm/kernels.py:97
static void adj_wall_constraint_0(
    wp::vec_t<2, wp::float32> var_v_new,
    wp::vec_t<2, wp::float32> var_v_old,
    wp::vec_t<2, wp::float32> var_acc,
    wp::int32 var_axis,
    wp::float32 var_inward,
    wp::float32 var_dt,
    wp::float32 var_mu,
    wp::int32 var_contact,
    wp::vec_t<2, wp::float32> & adj_v_new,
    wp::vec_t<2, wp::float32> & adj_v_old,
    wp::vec_t<2, wp::float32> & adj_acc,
    wp::int32 & adj_axis,
    wp::float32 & adj_inward,
    wp::float32 & adj_dt,
    wp::float32 & adj_mu,
    wp::int32 & adj_contact,
    wp::vec_t<4, wp::float32> & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}

struct wp_args_grid_update_9253a6a6 {
    GridSpec_2badfcc9 grid;
    wp::float32 dt;
    wp::float32 damping;
    wp::float32 wall_friction;
    wp::int32 contact;
    wp::array_t<wp::float32> grid_m;
    wp::array_t<wp::vec_t<2, wp::float32>> grid_mv;
    wp::array_t<wp::vec_t<2, wp::float32>> grid_f;
    wp::array_t<wp::vec_t<2, wp::float32>> grid_v_old;
    wp::array_t<wp::vec_t<2, wp::float32>> grid_v;
};


template <bool wp_linear_contiguous>
static void grid_update_9253a6a6_cpu_kernel_forward(
    wp::launch_bounds_t<1> dim,
    size_t task_index,
    wp_args_grid_update_9253a6a6 *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;
    wp_args_grid_update_9253a6a6 wp_contiguous_args;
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
    GridSpec_2badfcc9 var_grid = _wp_args->grid;
    wp::float32 var_dt = _wp_args->dt;
    wp::float32 var_damping = _wp_args->damping;
    wp::float32 var_wall_friction = _wp_args->wall_friction;
    wp::int32 var_contact = _wp_args->contact;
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
    const wp::int32 var_72 = 0;
    wp::float32 var_73;
    const wp::int32 var_74 = 1;
    wp::float32 var_75;
    const wp::int32 var_76 = 0;
    wp::float32 var_77;
    const wp::int32 var_78 = 1;
    wp::float32 var_79;
    wp::vec_t<4, wp::float32> var_80;
    bool var_81;
    const wp::int32 var_82 = 0;
    const wp::float32 var_83 = 1.0;
    wp::vec_t<4, wp::float32> var_84;
    wp::float32* var_85;
    wp::float32 var_86;
    wp::float32 var_87;
    bool var_88;
    const wp::int32 var_89 = 0;
    const wp::float32 var_90 = -1.0;
    wp::vec_t<4, wp::float32> var_91;
    wp::vec_t<4, wp::float32> var_92;
    wp::vec_t<4, wp::float32> var_93;
    const wp::int32 var_94 = 0;
    wp::float32 var_95;
    const wp::int32 var_96 = 1;
    wp::float32 var_97;
    wp::vec_t<2, wp::float32> var_98;
    const wp::int32 var_99 = 2;
    wp::float32 var_100;
    const wp::int32 var_101 = 3;
    wp::float32 var_102;
    wp::vec_t<2, wp::float32> var_103;
    bool var_104;
    const wp::int32 var_105 = 1;
    const wp::float32 var_106 = 1.0;
    wp::vec_t<4, wp::float32> var_107;
    wp::float32* var_108;
    wp::float32 var_109;
    wp::float32 var_110;
    bool var_111;
    const wp::int32 var_112 = 1;
    const wp::float32 var_113 = -1.0;
    wp::vec_t<4, wp::float32> var_114;
    wp::vec_t<4, wp::float32> var_115;
    wp::vec_t<4, wp::float32> var_116;
    const wp::int32 var_117 = 0;
    wp::float32 var_118;
    const wp::int32 var_119 = 1;
    wp::float32 var_120;
    wp::vec_t<2, wp::float32> var_121;
    const wp::int32 var_122 = 2;
    wp::float32 var_123;
    const wp::int32 var_124 = 3;
    wp::float32 var_125;
    wp::vec_t<2, wp::float32> var_126;
    //---------
    // forward
    // def grid_update(                                                                       <L 125>
    // idx = wp.tid()                                                                         <L 138>
    var_0 = builtin_tid1d();
    // m = grid_m[idx]                                                                        <L 139>
    var_1 = wp::address(var_grid_m, var_0);
    var_3 = wp::load(var_1);
    var_2 = wp::copy(var_3);
    // if m <= grid.mass_threshold:                                                           <L 140>
    var_4 = &((var_grid).mass_threshold);
    var_6 = wp::load(var_4);
    var_5 = (var_2 <= var_6);
    if (var_5) {
        // grid_v_old[idx] = wp.vec2(0.0, 0.0)                                                <L 141>
        var_9 = wp::vec_t<2, wp::float32>(var_7, var_8);
        wp::array_store(var_grid_v_old, var_0, var_9);
        // grid_v[idx] = wp.vec2(0.0, 0.0)                                                    <L 142>
        var_12 = wp::vec_t<2, wp::float32>(var_10, var_11);
        wp::array_store(var_grid_v, var_0, var_12);
        // return                                                                             <L 143>
        return;
    }
    // v_old = grid_mv[idx] / m                                                               <L 144>
    var_13 = wp::address(var_grid_mv, var_0);
    var_15 = wp::load(var_13);
    var_14 = wp::div(var_15, var_2);
    // f = grid_f[idx]                                                                        <L 145>
    var_16 = wp::address(var_grid_f, var_0);
    var_18 = wp::load(var_16);
    var_17 = wp::copy(var_18);
    // f_damped = wp.vec2(                                                                    <L 147>
    // f[0] - damping * wp.abs(f[0]) * wp.sign(v_old[0]),                                     <L 148>
    var_20 = wp::extract(var_17, var_19);
    var_22 = wp::extract(var_17, var_21);
    var_23 = wp::abs(var_22);
    var_24 = wp::mul(var_damping, var_23);
    var_26 = wp::extract(var_14, var_25);
    var_27 = wp::sign(var_26);
    var_28 = wp::mul(var_24, var_27);
    var_29 = wp::sub(var_20, var_28);
    // f[1] - damping * wp.abs(f[1]) * wp.sign(v_old[1]),                                     <L 149>
    var_31 = wp::extract(var_17, var_30);
    var_33 = wp::extract(var_17, var_32);
    var_34 = wp::abs(var_33);
    var_35 = wp::mul(var_damping, var_34);
    var_37 = wp::extract(var_14, var_36);
    var_38 = wp::sign(var_37);
    var_39 = wp::mul(var_35, var_38);
    var_40 = wp::sub(var_31, var_39);
    var_41 = wp::vec_t<2, wp::float32>(var_29, var_40);
    // acc = f_damped / m                                                                     <L 151>
    var_42 = wp::div(var_41, var_2);
    // v_new = v_old + acc * dt                                                               <L 152>
    var_43 = wp::mul(var_42, var_dt);
    var_44 = wp::add(var_14, var_43);
    // j = idx % grid.ny                                                                      <L 153>
    var_45 = &((var_grid).ny);
    var_47 = wp::load(var_45);
    var_46 = wp::mod(var_0, var_47);
    // i = (idx / grid.ny) % grid.nx                                                          <L 154>
    var_48 = &((var_grid).ny);
    var_50 = wp::load(var_48);
    var_49 = wp::div(var_0, var_50);
    var_51 = &((var_grid).nx);
    var_53 = wp::load(var_51);
    var_52 = wp::mod(var_49, var_53);
    // xi = float(i - grid.pad) * grid.dx                                                     <L 155>
    var_54 = &((var_grid).pad);
    var_56 = wp::load(var_54);
    var_55 = wp::sub(var_52, var_56);
    var_57 = wp::float(var_55);
    var_58 = &((var_grid).dx);
    var_60 = wp::load(var_58);
    var_59 = wp::mul(var_57, var_60);
    // yj = float(j - grid.pad) * grid.dx                                                     <L 156>
    var_61 = &((var_grid).pad);
    var_63 = wp::load(var_61);
    var_62 = wp::sub(var_46, var_63);
    var_64 = wp::float(var_62);
    var_65 = &((var_grid).dx);
    var_67 = wp::load(var_65);
    var_66 = wp::mul(var_64, var_67);
    // eps = 1.0e-6 * grid.dx                                                                 <L 157>
    var_69 = &((var_grid).dx);
    var_71 = wp::load(var_69);
    var_70 = wp::mul(var_68, var_71);
    // out = wp.vec4(v_new[0], v_new[1], v_old[0], v_old[1])                                  <L 159>
    var_73 = wp::extract(var_44, var_72);
    var_75 = wp::extract(var_44, var_74);
    var_77 = wp::extract(var_14, var_76);
    var_79 = wp::extract(var_14, var_78);
    var_80 = wp::vec_t<4, wp::float32>(var_73, var_75, var_77, var_79);
    // if xi <= eps:                                                                          <L 160>
    var_81 = (var_59 <= var_70);
    if (var_81) {
        // out = wall_constraint(v_new, v_old, acc, 0, 1.0, dt, wall_friction, contact)       <L 161>
        var_84 = wall_constraint_0(var_44, var_14, var_42, var_82, var_83, var_dt, var_wall_friction, var_contact);
    }
    if (!var_81) {
        // elif xi >= grid.length_x - eps:                                                    <L 162>
        var_85 = &((var_grid).length_x);
        var_87 = wp::load(var_85);
        var_86 = wp::sub(var_87, var_70);
        var_88 = (var_59 >= var_86);
        if (var_88) {
            // out = wall_constraint(v_new, v_old, acc, 0, -1.0, dt, wall_friction, contact)       <L 163>
            var_91 = wall_constraint_0(var_44, var_14, var_42, var_89, var_90, var_dt, var_wall_friction, var_contact);
        }
        var_92 = wp::where(var_88, var_91, var_80);
    }
    var_93 = wp::where(var_81, var_84, var_92);
    // v_new = wp.vec2(out[0], out[1])                                                        <L 164>
    var_95 = wp::extract(var_93, var_94);
    var_97 = wp::extract(var_93, var_96);
    var_98 = wp::vec_t<2, wp::float32>(var_95, var_97);
    // v_old = wp.vec2(out[2], out[3])                                                        <L 165>
    var_100 = wp::extract(var_93, var_99);
    var_102 = wp::extract(var_93, var_101);
    var_103 = wp::vec_t<2, wp::float32>(var_100, var_102);
    // if yj <= eps:                                                                          <L 166>
    var_104 = (var_66 <= var_70);
    if (var_104) {
        // out = wall_constraint(v_new, v_old, acc, 1, 1.0, dt, wall_friction, contact)       <L 167>
        var_107 = wall_constraint_0(var_98, var_103, var_42, var_105, var_106, var_dt, var_wall_friction, var_contact);
    }
    if (!var_104) {
        // elif yj >= grid.length_y - eps:                                                    <L 168>
        var_108 = &((var_grid).length_y);
        var_110 = wp::load(var_108);
        var_109 = wp::sub(var_110, var_70);
        var_111 = (var_66 >= var_109);
        if (var_111) {
            // out = wall_constraint(v_new, v_old, acc, 1, -1.0, dt, wall_friction, contact)       <L 169>
            var_114 = wall_constraint_0(var_98, var_103, var_42, var_112, var_113, var_dt, var_wall_friction, var_contact);
        }
        var_115 = wp::where(var_111, var_114, var_93);
    }
    var_116 = wp::where(var_104, var_107, var_115);
    // grid_v[idx] = wp.vec2(out[0], out[1])                                                  <L 170>
    var_118 = wp::extract(var_116, var_117);
    var_120 = wp::extract(var_116, var_119);
    var_121 = wp::vec_t<2, wp::float32>(var_118, var_120);
    wp::array_store(var_grid_v, var_0, var_121);
    // grid_v_old[idx] = wp.vec2(out[2], out[3])                                              <L 171>
    var_123 = wp::extract(var_116, var_122);
    var_125 = wp::extract(var_116, var_124);
    var_126 = wp::vec_t<2, wp::float32>(var_123, var_125);
    wp::array_store(var_grid_v_old, var_0, var_126);
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void grid_update_9253a6a6_cpu_forward_tasks(
    wp::launch_bounds_t<1> *dim,
    wp_args_grid_update_9253a6a6 *_wp_args)
{
    for (size_t task_index = 0; task_index < dim->size; ++task_index)
    {
        grid_update_9253a6a6_cpu_kernel_forward<wp_linear_contiguous>(*dim, task_index, _wp_args);
    }
}

static WP_FORCEINLINE void grid_update_9253a6a6_cpu_forward_dispatch(
    wp::launch_bounds_t<1> *dim,
    wp_args_grid_update_9253a6a6 *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    const bool wp_linear_contiguous = dim->coord_mult == 1 && ((_wp_args->grid_m.strides[0] == (int)sizeof(wp::float32)) & (_wp_args->grid_mv.strides[0] == (int)sizeof(wp::vec_t<2, wp::float32>)) & (_wp_args->grid_f.strides[0] == (int)sizeof(wp::vec_t<2, wp::float32>)) & (_wp_args->grid_v_old.strides[0] == (int)sizeof(wp::vec_t<2, wp::float32>)) & (_wp_args->grid_v.strides[0] == (int)sizeof(wp::vec_t<2, wp::float32>)));
    if (wp_linear_contiguous)
        grid_update_9253a6a6_cpu_forward_tasks<true>(dim, _wp_args);
    else
        grid_update_9253a6a6_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void grid_update_9253a6a6_cpu_forward(
    wp::launch_bounds_t<1> *dim,
    wp_args_grid_update_9253a6a6 *_wp_args)
{
    grid_update_9253a6a6_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

