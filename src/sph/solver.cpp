#include "sph/solver.hpp"

#include <algorithm>
#include <cmath>
#include <istream>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "sph/binary_io.hpp"
#include "sph/dummy_walls.hpp"
#include "sph/interaction.hpp"
#include "sph/kernels.hpp"

namespace sph {

std::string kernel_name(KernelType k) {
  switch (k) {
    case KernelType::CubicSpline: return std::string(CubicSpline::name);
    case KernelType::Gaussian: return std::string(Gaussian::name);
    case KernelType::WendlandC2: return std::string(WendlandC2::name);
  }
  return "?";
}
double kernel_support_ratio(KernelType k) {
  switch (k) {
    case KernelType::CubicSpline: return CubicSpline::support_ratio;
    case KernelType::Gaussian: return Gaussian::support_ratio;
    case KernelType::WendlandC2: return WendlandC2::support_ratio;
  }
  return 2.0;
}

std::vector<std::string> PhysicsConfig::effect_names() const {
  std::vector<std::string> n{"continuity", "pressure_gradient", "tait_eos", kernel_name(kernel)};
  if (artificial_viscosity) n.emplace_back(ArtificialViscosity::name);
  if (laminar_viscosity) n.emplace_back(LaminarViscosity::name);
  if (density_diffusion)
    n.emplace_back(std::string(DensityDiffusion::name) +
                   (density_diffusion->variant == DensityDiffusion::Variant::Fourtakas ? " (fourtakas)" : " (molteni_colagrossi)"));
  if (gravity) n.emplace_back(Gravity::name);
  if (lennard_jones_wall) n.emplace_back(LennardJonesWall::name);
  if (dummy_walls) n.emplace_back(std::string(DummyParticleWalls::name) + (dummy_walls->no_slip ? " (no slip)" : " (free slip)"));
  if (energy) n.emplace_back(EnergyEquation::name);
  if (sponge) n.emplace_back(SpongeLayer::name);
  if (shifting) n.emplace_back(ParticleShifting::name);
  n.emplace_back(integrator == Integrator::Symplectic ? "symplectic_integrator" : "leap_frog_integrator");
  return n;
}

void FluidParticles::resize(std::size_t n, bool with_energy) {
  for (auto* v : {&x, &y, &vx, &vy, &rho, &ax, &ay, &drho, &p, &p_over_rho2, &c}) v->resize(n);
  e.resize(with_energy ? n : 0);
  de.resize(with_energy ? n : 0);
  id.resize(n);
}

void FluidParticles::permute(const std::vector<std::uint32_t>& perm, std::vector<double>& scratch,
                             std::vector<std::uint32_t>& scratch_id) {
  for (auto* v : {&x, &y, &vx, &vy, &rho, &ax, &ay, &drho, &e, &de})
    if (!v->empty()) apply_permutation(*v, perm, scratch);
  apply_permutation(id, perm, scratch_id);
}

void WallParticles::permute(const std::vector<std::uint32_t>& perm, std::vector<double>& scratch,
                            std::vector<std::uint16_t>& scratch_body) {
  for (auto* v : {&x0, &y0, &x, &y, &vx, &vy, &p, &rho, &p_over_rho2, &c, &vx_visc, &vy_visc})
    if (!v->empty()) apply_permutation(*v, perm, scratch);
  apply_permutation(body, perm, scratch_body);
}

Solver::Solver(PhysicsConfig config, FluidParticles fluid, WallParticles walls,
               std::vector<BodyMotion> motions)
    : config_(std::move(config)), fluid_(std::move(fluid)), walls_(std::move(walls)),
      motions_(std::move(motions)) {
  const auto& c = config_;
  if (c.artificial_viscosity && c.laminar_viscosity)
    throw std::invalid_argument("Solver: artificial and laminar viscosity are exclusive");
  if (!(c.spacing_m > 0) || !(c.smoothing_length_m > 0) || !(c.eos.c0 > 0) || !(c.eos.rho0 > 0))
    throw std::invalid_argument("Solver: spacing, smoothing length, c0 and rho0 must be positive");
  if (fluid_.size() == 0) throw std::invalid_argument("Solver: no fluid particles");
  if (fluid_.size() >= (1ull << 32) || walls_.size() >= (1ull << 32))
    throw std::invalid_argument("Solver: too many particles");
  for (const auto& m : motions_) walls_move_ = walls_move_ || static_cast<bool>(m);
  const Box& d = c.domain;
  const double support = kernel_support_ratio(c.kernel) * c.smoothing_length_m;
  if (!(c.neighbour_skin_ratio >= 0 && c.neighbour_skin_ratio <= 1))
    throw std::invalid_argument("Solver: neighbour_skin_ratio must be in [0, 1]");
  skin_ = c.neighbour_skin_ratio * support;
  fluid_grid_ = NeighbourGrid(d.xmin, d.ymin, d.xmax, d.ymax, support + skin_);
  if (c.dummy_walls) {
    if (!(walls_.mass > 0)) throw std::invalid_argument("Solver: dummy-particle walls need the wall particles' mass");
    for (auto* v : {&walls_.p, &walls_.rho, &walls_.p_over_rho2, &walls_.c}) v->assign(walls_.size(), 0.0);
    if (c.dummy_walls->no_slip) {
      walls_.vx_visc.assign(walls_.size(), 0.0);
      walls_.vy_visc.assign(walls_.size(), 0.0);
    }
  }
  if (uses_wall_grid()) {
    // Cells as large as the widest wall interaction (the LJ cut-off or the kernel support) and the skin.
    wall_range_ = std::max(c.lennard_jones_wall ? c.lennard_jones_wall->r0 : 0.0, c.dummy_walls ? support : 0.0);
    wall_grid_ = NeighbourGrid(d.xmin, d.ymin, d.xmax, d.ymax, wall_range_ + skin_);
    move_walls(0.0);
  }
  if (c.energy && fluid_.e.size() != fluid_.size()) fluid_.e.assign(fluid_.size(), 0.0);
  if (c.energy) fluid_.de.assign(fluid_.size(), 0.0);
  update_neighbours(true);
  compute_rates(fluid_.vx, fluid_.vy, fluid_.rho);
  check_health();  // the initial state too: a fault planted in it is reported at step 0
}

void Solver::update_neighbours(bool force) {
  auto& f = fluid_;
  const std::size_t n = f.size(), nw = walls_.size();
  const bool wall_lists = uses_wall_grid();
  if (!force) {
    // A fluid pair closes by at most 2 d_f, a fluid-wall pair by d_f + d_w.
    double d2f = 0, d2w = 0;
#pragma omp parallel for schedule(static) reduction(max : d2f)
    for (std::size_t i = 0; i < n; ++i) {
      const double dx = f.x[i] - x_ref_[i], dy = f.y[i] - y_ref_[i];
      d2f = std::max(d2f, dx * dx + dy * dy);
    }
    if (wall_lists && walls_move_)
      for (std::size_t k = 0; k < nw; ++k) {
        const double dx = walls_.x[k] - wx_ref_[k], dy = walls_.y[k] - wy_ref_[k];
        d2w = std::max(d2w, dx * dx + dy * dy);
      }
    const double df = std::sqrt(d2f), dw = std::sqrt(d2w);
    if (2.0 * df < skin_ && (!wall_lists || df + dw < skin_)) return;
  }
  ++rebuilds_;
  fluid_grid_.sort(f.x.data(), f.y.data(), n, perm_);
  f.permute(perm_, scratch_, scratch_id_);
  x_ref_ = f.x;
  y_ref_ = f.y;
  if (wall_lists) {
    wall_grid_.sort(walls_.x.data(), walls_.y.data(), nw, perm_);
    walls_.permute(perm_, scratch_wall_, scratch_body_);
    wx_ref_ = walls_.x;
    wy_ref_ = walls_.y;
  }
  build_lists();
}

void Solver::build_lists() {
  const std::size_t n = fluid_.size(), nw = walls_.size();
  const double support = kernel_support_ratio(config_.kernel) * config_.smoothing_length_m;
  fluid_fluid_.build(fluid_grid_, x_ref_.data(), y_ref_.data(), n, x_ref_.data(), y_ref_.data(), support + skin_, true);
  if (uses_wall_grid()) {
    fluid_wall_.build(wall_grid_, x_ref_.data(), y_ref_.data(), n, wx_ref_.data(), wy_ref_.data(), wall_range_ + skin_, false);
    if (config_.dummy_walls)
      wall_fluid_.build(fluid_grid_, wx_ref_.data(), wy_ref_.data(), nw, x_ref_.data(), y_ref_.data(), support + skin_, false);
  }
}

void Solver::move_walls(double t) {
  // Each body's motion once, then every particle of it.
  body_state_.assign(motions_.size(), RigidState{});
  body_ax_.assign(motions_.size(), 0.0);
  body_ay_.assign(motions_.size(), 0.0);
  for (std::size_t b = 0; b < motions_.size(); ++b)
    if (motions_[b]) {
      body_state_[b] = motions_[b](t);
      body_ax_[b] = body_state_[b].ax;
      body_ay_[b] = body_state_[b].ay;
    }
  for (std::size_t k = 0; k < walls_.size(); ++k) {
    const std::size_t b = walls_.body[k];
    if (b >= motions_.size() || !motions_[b]) continue;
    const RigidState& s = body_state_[b];
    walls_.x[k] = walls_.x0[k] + s.dx;
    walls_.y[k] = walls_.y0[k] + s.dy;
    walls_.vx[k] = s.vx;
    walls_.vy[k] = s.vy;
  }
}

// Calls fn with the scene's kernel object of smoothing length h: each pass is compiled once
// per kernel, and the choice is made here, once per call.
template <class Fn>
static void with_kernel(KernelType k, double h, Fn&& fn) {
  switch (k) {
    case KernelType::CubicSpline: fn(CubicSpline(h)); break;
    case KernelType::Gaussian: fn(Gaussian(h)); break;
    case KernelType::WendlandC2: fn(WendlandC2(h)); break;
  }
}

// The scene's choices resolved once per call into one compiled combination of the pair loop.
template <class Kernel, ViscosityModel V>
static std::uint64_t run_fluid_pass(const Kernel& W, bool diffusion, const NeighbourList& g, std::size_t n,
                                    const RateInputs& in, const RateOutputs& out) {
  return diffusion ? fluid_pair_pass<Kernel, V, true>(W, g, n, in, out)
                   : fluid_pair_pass<Kernel, V, false>(W, g, n, in, out);
}
template <class Kernel>
static std::uint64_t run_fluid_pass(const Kernel& W, ViscosityModel v, bool diffusion, const NeighbourList& g,
                                    std::size_t n, const RateInputs& in, const RateOutputs& out) {
  switch (v) {
    case ViscosityModel::Artificial: return run_fluid_pass<Kernel, ViscosityModel::Artificial>(W, diffusion, g, n, in, out);
    case ViscosityModel::Laminar: return run_fluid_pass<Kernel, ViscosityModel::Laminar>(W, diffusion, g, n, in, out);
    default: return run_fluid_pass<Kernel, ViscosityModel::None>(W, diffusion, g, n, in, out);
  }
}

void Solver::compute_rates(const std::vector<double>& vx, const std::vector<double>& vy,
                           const std::vector<double>& rho) {
  auto& f = fluid_;
  const std::size_t n = f.size();
  const TaitEOS& eos = config_.eos;
  // Equation of state at the evaluation level.
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    f.p[i] = eos.pressure(rho[i]);
    f.p_over_rho2[i] = f.p[i] / (rho[i] * rho[i]);
    f.c[i] = eos.sound_speed(rho[i]);
  }
  mu_max_.resize(n);
  const double h = config_.smoothing_length_m;
  RateInputs in{f.x.data(), f.y.data(), vx.data(), vy.data(), rho.data(), f.p_over_rho2.data(),
                f.c.data(), f.mass, h, 0.01 * h * h,
                config_.artificial_viscosity.value_or(ArtificialViscosity{})};
  RateOutputs out{f.ax.data(), f.ay.data(), f.drho.data(), mu_max_.data()};
  const bool av = config_.artificial_viscosity.has_value();
  const ViscosityModel visc = av ? ViscosityModel::Artificial
                                 : (config_.laminar_viscosity ? ViscosityModel::Laminar : ViscosityModel::None);
  if (config_.laminar_viscosity) in.nu = config_.laminar_viscosity->nu;
  const bool diffusion = config_.density_diffusion.has_value();
  if (diffusion) {
    const auto& dd = *config_.density_diffusion;
    in.diffusion = 2.0 * dd.delta * h * eos.c0;
    rho_h_.resize(n);
    const bool hydro = dd.variant == DensityDiffusion::Variant::Fourtakas;
    if (hydro && rho_h_table_.empty()) {
      const double g = config_.gravity ? config_.gravity->g : 0.0;
      const Box& box = config_.domain;
      const double dy = 1e-3 * config_.spacing_m;
      rho_h_y0_ = box.ymin;
      rho_h_inv_dy_ = 1.0 / dy;
      const std::size_t m = static_cast<std::size_t>((box.ymax - box.ymin) / dy) + 2;
      rho_h_table_.resize(m);
      for (std::size_t k = 0; k < m; ++k) {
        const double depth = dd.still_level_m - (box.ymin + k * dy);
        rho_h_table_[k] = eos.hydrostatic_density(std::max(depth, -0.5 * eos.B() / (eos.rho0 * g + 1e-300)), g);
      }
    }
    const std::size_t last = rho_h_table_.size() >= 2 ? rho_h_table_.size() - 2 : 0;
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      if (!hydro) { rho_h_[i] = eos.rho0; continue; }
      const double u = std::clamp((f.y[i] - rho_h_y0_) * rho_h_inv_dy_, 0.0, static_cast<double>(last));
      const std::size_t k = static_cast<std::size_t>(u);
      const double w = u - k;
      rho_h_[i] = (1 - w) * rho_h_table_[k] + w * rho_h_table_[k + 1];
    }
    in.rho_h = rho_h_.data();
  }
  const double g = config_.gravity ? config_.gravity->g : 0.0;
  // The walls' work on the fluid (energy audit): only when some wall moves.
  const bool power = walls_move_ && walls_.size() > 0;
  if (power) wall_power_.assign(n, 0.0);
  auto passes = [&](const auto& W) {
    pairs_ = run_fluid_pass(W, visc, diffusion, fluid_fluid_, n, in, out);
    if (config_.energy) energy_pass(W, fluid_fluid_, n, in, av, f.de.data());
    if (config_.dummy_walls && walls_.size() > 0) {
      const bool no_slip = config_.dummy_walls->no_slip;
      WallPressureInputs wp{f.x.data(), f.y.data(), vx.data(), vy.data(), rho.data(), f.p.data(), n,
                            &body_ax_, &body_ay_, g, no_slip};
      wall_pressure_pass(W, wall_fluid_, eos, wp, walls_);
      using KW = std::decay_t<decltype(W)>;
      auto wall_pass = [&]<bool NoSlip, bool Power>() {
        double* pw = Power ? wall_power_.data() : nullptr;
        switch (visc) {
          case ViscosityModel::Artificial: fluid_wall_pass<KW, ViscosityModel::Artificial, NoSlip, Power>(W, fluid_wall_, walls_, n, in, out, pw); break;
          case ViscosityModel::Laminar: fluid_wall_pass<KW, ViscosityModel::Laminar, NoSlip, Power>(W, fluid_wall_, walls_, n, in, out, pw); break;
          default: fluid_wall_pass<KW, ViscosityModel::None, NoSlip, Power>(W, fluid_wall_, walls_, n, in, out, pw); break;
        }
      };
      if (no_slip) power ? wall_pass.template operator()<true, true>() : wall_pass.template operator()<true, false>();
      else power ? wall_pass.template operator()<false, true>() : wall_pass.template operator()<false, false>();
    }
  };
  with_kernel(config_.kernel, h, passes);
  if (config_.lennard_jones_wall && walls_.size() > 0) {
    if (power)
      lennard_jones_pass<true>(*config_.lennard_jones_wall, fluid_wall_, walls_, n, f.x.data(), f.y.data(),
                               f.ax.data(), f.ay.data(), wall_power_.data());
    else
      lennard_jones_pass(*config_.lennard_jones_wall, fluid_wall_, walls_, n, f.x.data(), f.y.data(), f.ax.data(),
                         f.ay.data());
  }
  // Summed in index order, one thread: the same on any thread count.
  double P = 0;
  if (power)
    for (std::size_t i = 0; i < n; ++i) P += wall_power_[i];
  wall_power_W_ = f.mass * P;
  double a2max = 0, v2max = 0, cmax = 0;
#pragma omp parallel for schedule(static) reduction(max : a2max, v2max, cmax)
  for (std::size_t i = 0; i < n; ++i) {
    f.ay[i] -= g;
    a2max = std::max(a2max, f.ax[i] * f.ax[i] + f.ay[i] * f.ay[i]);
    v2max = std::max(v2max, vx[i] * vx[i] + vy[i] * vy[i]);
    cmax = std::max(cmax, f.c[i] + mu_max_[i]);
  }
  a_max_ = std::sqrt(a2max);
  v_max_ = std::sqrt(v2max);
  c_max_ = cmax;
}

TimeStepInfo Solver::time_step_bound() const {
  const auto& ts = config_.time_step;
  const double h = config_.smoothing_length_m;
  TimeStepInfo info;
  // Courant: the signal speed includes the artificial-viscosity term max_j |mu_ij|.
  info.courant = ts.courant * h / (c_max_ + v_max_);
  // Viscous: the effective kinematic viscosity of the artificial viscosity,
  // nu = alpha h c0 / 8 in 2-D (Monaghan 2005).
  const double nu = config_.artificial_viscosity ? config_.artificial_viscosity->alpha * h * config_.eos.c0 / 8.0
                    : config_.laminar_viscosity  ? config_.laminar_viscosity->nu
                                                 : 0.0;
  info.viscous = nu > 0 ? ts.viscous * h * h / nu : ts.max_dt_s;
  info.force = a_max_ > 0 ? ts.force * std::sqrt(h / a_max_) : ts.max_dt_s;
  info.dt = std::min({info.courant, info.viscous, info.force, ts.max_dt_s});
  return info;
}

void Solver::move_walls_to(double t) {
  if (walls_move_) move_walls(t);
}

// Rates at the current positions, with velocity and density predicted `ahead` seconds on from
// the stored ones with the stored rates (both integrators need the velocity-dependent forces
// at a level where the velocity is not yet known).
void Solver::evaluate_rates_ahead(double ahead) {
  auto& f = fluid_;
  const std::size_t n = f.size();
  vx_pred_.resize(n); vy_pred_.resize(n); rho_pred_.resize(n);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    vx_pred_[i] = f.vx[i] + ahead * f.ax[i];
    vy_pred_[i] = f.vy[i] + ahead * f.ay[i];
    rho_pred_[i] = f.rho[i] + ahead * f.drho[i];
  }
  compute_rates(vx_pred_, vy_pred_, rho_pred_);
}

// Leap-frog in kick-drift-kick form (Monaghan 2005, sec. 6): half kick and full drift with
// the rates at level n; velocity and density at n+1 predicted with the same rates, the rates
// evaluated there, and a second half kick.
void Solver::advance_leap_frog(double dt) {
  auto& f = fluid_;
  const std::size_t n = f.size();
  const double half = 0.5 * dt;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    f.vx[i] += half * f.ax[i];
    f.vy[i] += half * f.ay[i];
    f.rho[i] += half * f.drho[i];
    f.x[i] += dt * f.vx[i];
    f.y[i] += dt * f.vy[i];
  }
  if (config_.energy)
    for (std::size_t i = 0; i < n; ++i) f.e[i] += half * f.de[i];
  move_walls_to(time_ + dt);
  update_neighbours();
  const double power_before = wall_power_W_;
  evaluate_rates_ahead(half);
  wall_work_J_ += half * (power_before + wall_power_W_);  // the trapezoid of the two half kicks
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    f.vx[i] += half * f.ax[i];
    f.vy[i] += half * f.ay[i];
    f.rho[i] += half * f.drho[i];
  }
  if (config_.energy)
    for (std::size_t i = 0; i < n; ++i) f.e[i] += half * f.de[i];
}

// Symplectic position Verlet (Leimkuhler, Reich & Skeel 1996; the DualSPHysics form,
// Gomez-Gesteira et al. 2012): drift half a step, evaluate the rates at n+1/2 (velocity and
// density there predicted with the previous half-step rates), kick the velocity a full step,
// drift the second half with the new velocity; density by rho^{n+1} = rho^n (2 - eps)/(2 + eps),
// eps = -(drho/rho)^{n+1/2} dt. One force evaluation per step, like the leap-frog.
void Solver::advance_symplectic(double dt) {
  auto& f = fluid_;
  const std::size_t n = f.size();
  const double half = 0.5 * dt;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    f.x[i] += half * f.vx[i];
    f.y[i] += half * f.vy[i];
  }
  move_walls_to(time_ + half);
  update_neighbours();
  evaluate_rates_ahead(half);
  wall_work_J_ += dt * wall_power_W_;  // the one kick, with the rates at n + 1/2
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    f.vx[i] += dt * f.ax[i];
    f.vy[i] += dt * f.ay[i];
    f.x[i] += half * f.vx[i];
    f.y[i] += half * f.vy[i];
    const double eps = -f.drho[i] / rho_pred_[i] * dt;
    f.rho[i] *= (2.0 - eps) / (2.0 + eps);
  }
  if (config_.energy)
    for (std::size_t i = 0; i < n; ++i) f.e[i] += dt * f.de[i];
  move_walls_to(time_ + dt);
}

const Health& Solver::step(double dt_limit) {
  if (!health_.ok) return health_;
  last_dt_ = time_step_bound();
  const double dt = std::min(last_dt_.dt, dt_limit);
  if (!(dt >= config_.time_step.min_dt_s)) {
    health_ = {false, "time step", "", steps_, time_, -1, dt};
    std::ostringstream s;
    s << "time step collapsed to " << dt << " s (a_max = " << a_max_ << " m/s^2)";
    health_.detail = s.str();
    return health_;
  }
  last_dt_.dt = dt;
  auto& f = fluid_;
  const std::size_t n = f.size();
  last_good_.x = f.x; last_good_.y = f.y; last_good_.vx = f.vx; last_good_.vy = f.vy;
  last_good_.rho = f.rho; last_good_.id = f.id; last_good_.mass = f.mass;
  last_good_time_ = time_;
  try {
    if (config_.integrator == Integrator::Symplectic) advance_symplectic(dt);
    else advance_leap_frog(dt);
  } catch (const std::runtime_error& e) {
    health_ = {false, "neighbours", e.what(), steps_ + 1, time_ + dt, -1, 0};
    return health_;
  }
  if (config_.sponge) {
    const SpongeLayer& sp = *config_.sponge;
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      const double sig = sp.sigma(f.x[i]);
      if (sig > 0) {
        const double damp = std::exp(-dt * sig);
        f.vx[i] *= damp;
        f.vy[i] *= damp;
      }
    }
  }
  if (config_.shifting) shift_particles(dt);
  if (damping_timescale_s_ > 0) {
    const double damp = std::exp(-dt / damping_timescale_s_);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) { f.vx[i] *= damp; f.vy[i] *= damp; }
  }
  time_ += dt;
  ++steps_;
  check_health();
  return health_;
}

const Health& Solver::settle(double duration_s, double timescale_s) {
  if (!(duration_s > 0)) return health_;
  const bool moved = walls_move_;
  walls_move_ = false;  // walls stay at their t = 0 position
  damping_timescale_s_ = timescale_s;
  while (health_.ok && time_ < duration_s * (1 - 1e-12)) step(duration_s - time_);
  damping_timescale_s_ = 0;
  walls_move_ = moved;
  settle_steps_ = steps_;
  if (health_.ok) {
    time_ = 0;
    steps_ = 0;
    wall_work_J_ = 0;
  }
  return health_;
}

// Particle shifting (effects.hpp): the shift of every particle from the same positions, then
// all moved at once; the next step's list check counts the shift in the displacement.
void Solver::shift_particles(double dt) {
  auto& f = fluid_;
  const std::size_t n = f.size();
  const ParticleShifting& sh = *config_.shifting;
  const double h = config_.smoothing_length_m;
  shift_x_.resize(n);
  shift_y_.resize(n);
  const bool walls = config_.dummy_walls.has_value() && walls_.size() > 0;
  update_neighbours();  // the step has moved the particles since the rates were evaluated
  auto pass = [&](const auto& W) {
    const double support2 = W.support() * W.support();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      const double xi = f.x[i], yi = f.y[i];
      double gx = 0, gy = 0, div = 0;
      auto add = [&](double rx, double ry, double V) {
        const double r2 = rx * rx + ry * ry;
        if (r2 >= support2 || r2 <= 0.0) return;
        const double F = W.grad_over_r_inside(std::sqrt(r2));  // grad_i W = F r_ij
        gx += V * F * rx;
        gy += V * F * ry;
        div -= V * F * r2;  // sum V_j r_ji . grad_i W_ij
      };
      const std::uint32_t* nb = fluid_fluid_.row(i);
      for (std::uint32_t q = 0; q < fluid_fluid_.size(i); ++q) {
        const std::uint32_t j = nb[q];
        add(xi - f.x[j], yi - f.y[j], f.mass / f.rho[j]);
      }
      if (walls) {
        const std::uint32_t* nw = fluid_wall_.row(i);
        for (std::uint32_t q = 0; q < fluid_wall_.size(i); ++q) {
          const std::uint32_t k = nw[q];
          add(xi - walls_.x[k], yi - walls_.y[k], walls_.mass / walls_.rho[k]);
        }
      }
      const double speed = std::sqrt(f.vx[i] * f.vx[i] + f.vy[i] * f.vy[i]);
      const double D = div < sh.surface_threshold ? 0.0 : sh.A * h * speed * dt;
      shift_x_[i] = -D * gx;
      shift_y_[i] = -D * gy;
    }
  };
  with_kernel(config_.kernel, h, pass);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    f.x[i] += shift_x_[i];
    f.y[i] += shift_y_[i];
  }
}

void Solver::check_health() {
  const auto& f = fluid_;
  const std::size_t n = f.size();
  const double rho0 = config_.eos.rho0, bound = config_.max_density_deviation;
  const Box& d = config_.domain;
  double dev = 0;
  long bad = 0;
#pragma omp parallel for schedule(static) reduction(max : dev) reduction(+ : bad)
  for (std::size_t i = 0; i < n; ++i) {
    const double di = std::abs(f.rho[i] / rho0 - 1.0);
    const bool finite = std::isfinite(f.x[i]) && std::isfinite(f.y[i]) &&
                        std::isfinite(f.vx[i]) && std::isfinite(f.vy[i]) && std::isfinite(di);
    const bool inside = f.x[i] >= d.xmin && f.x[i] <= d.xmax && f.y[i] >= d.ymin && f.y[i] <= d.ymax;
    if (!finite || !inside || di > bound) ++bad;
    else dev = std::max(dev, di);
  }
  max_dev_seen_ = std::max(max_dev_seen_, dev);
  if (bad == 0) return;
  // Name the failing particle with the smallest id, so the report is the same on any thread count.
  std::size_t worst = n;
  std::string what;
  for (std::size_t i = 0; i < n; ++i) {
    const double di = std::abs(f.rho[i] / rho0 - 1.0);
    std::string q;
    if (!(std::isfinite(f.x[i]) && std::isfinite(f.y[i]) && std::isfinite(f.vx[i]) &&
          std::isfinite(f.vy[i]) && std::isfinite(di)))
      q = "non-finite state";
    else if (!(f.x[i] >= d.xmin && f.x[i] <= d.xmax && f.y[i] >= d.ymin && f.y[i] <= d.ymax))
      q = "left the tank";
    else if (di > bound)
      q = "density";
    if (!q.empty() && (worst == n || f.id[i] < f.id[worst])) { worst = i; what = q; }
  }
  health_.ok = false;
  health_.quantity = what;
  health_.step = steps_;
  health_.time_s = time_;
  health_.particle = f.id[worst];
  std::ostringstream s;
  s << "particle " << f.id[worst] << " at (" << f.x[worst] << ", " << f.y[worst] << ") m";
  if (what == "density") {
    health_.value = f.rho[worst] / rho0 - 1.0;
    s << " has density deviation " << health_.value << " beyond the bound " << bound;
  } else if (what == "left the tank") {
    health_.value = 0;
    s << " left the domain [" << d.xmin << ", " << d.xmax << "] x [" << d.ymin << ", " << d.ymax << "] m";
  } else {
    s << " has a non-finite position, velocity or density";
  }
  s << "; " << bad << " particle(s) failed at step " << steps_ << ", t = " << time_ << " s";
  health_.detail = s.str();
}

namespace {
constexpr std::uint64_t state_magic = 0x5350484653544131ull;  // "SPHFSTA1"
}

void Solver::save_state(std::ostream& out) const {
  using binary::put;
  put(out, state_magic);
  const auto& f = fluid_;
  for (const auto* v : {&f.x, &f.y, &f.vx, &f.vy, &f.rho, &f.e, &f.ax, &f.ay, &f.drho, &f.de, &f.p, &f.p_over_rho2, &f.c})
    put(out, *v);
  put(out, f.id);
  const auto& w = walls_;
  for (const auto* v : {&w.x0, &w.y0, &w.x, &w.y, &w.vx, &w.vy, &w.p, &w.rho, &w.p_over_rho2, &w.c, &w.vx_visc, &w.vy_visc})
    put(out, *v);
  put(out, w.body);
  for (const auto* v : {&x_ref_, &y_ref_, &wx_ref_, &wy_ref_, &mu_max_, &body_ax_, &body_ay_}) put(out, *v);
  put(out, body_state_);
  for (double v : {time_, a_max_, v_max_, c_max_, max_dev_seen_, wall_power_W_, wall_work_J_}) put(out, v);
  for (long v : {steps_, settle_steps_, rebuilds_}) put(out, v);
  put(out, pairs_);
  put(out, last_dt_);
}

void Solver::load_state(std::istream& in) {
  using binary::get;
  std::uint64_t magic = 0;
  get(in, magic);
  if (magic != state_magic) throw std::runtime_error("not a solver state");
  auto& f = fluid_;
  const std::size_t n = f.size(), nw = walls_.size();
  auto fixed = [&](auto& v, std::size_t expect, const char* what) {
    get(in, v, expect);
    if (v.size() != expect)
      throw std::runtime_error(std::string("the checkpoint's ") + what + " do not fit this scene (" +
                               std::to_string(v.size()) + " values, the scene builds " + std::to_string(expect) + ")");
  };
  const std::size_t ne = config_.energy ? n : 0;
  for (auto* v : {&f.x, &f.y, &f.vx, &f.vy, &f.rho}) fixed(*v, n, "fluid particles");
  for (auto* v : {&f.e}) fixed(*v, ne, "energy fields");
  for (auto* v : {&f.ax, &f.ay, &f.drho}) fixed(*v, n, "fluid particles");
  for (auto* v : {&f.de}) fixed(*v, ne, "energy fields");
  for (auto* v : {&f.p, &f.p_over_rho2, &f.c}) fixed(*v, n, "fluid particles");
  fixed(f.id, n, "fluid particles");
  auto& w = walls_;
  for (auto* v : {&w.x0, &w.y0, &w.x, &w.y, &w.vx, &w.vy}) fixed(*v, nw, "wall particles");
  const std::size_t nd = config_.dummy_walls ? nw : 0;
  for (auto* v : {&w.p, &w.rho, &w.p_over_rho2, &w.c}) fixed(*v, nd, "wall pressures");
  const std::size_t nv = config_.dummy_walls && config_.dummy_walls->no_slip ? nw : 0;
  for (auto* v : {&w.vx_visc, &w.vy_visc}) fixed(*v, nv, "wall velocities");
  fixed(w.body, nw, "wall particles");
  fixed(x_ref_, n, "list positions");
  fixed(y_ref_, n, "list positions");
  const std::size_t nr = uses_wall_grid() ? nw : 0;
  fixed(wx_ref_, nr, "wall list positions");
  fixed(wy_ref_, nr, "wall list positions");
  fixed(mu_max_, n, "fluid particles");
  fixed(body_ax_, motions_.size(), "wall bodies");
  fixed(body_ay_, motions_.size(), "wall bodies");
  fixed(body_state_, motions_.size(), "wall bodies");
  for (double* v : {&time_, &a_max_, &v_max_, &c_max_, &max_dev_seen_, &wall_power_W_, &wall_work_J_}) get(in, *v);
  for (long* v : {&steps_, &settle_steps_, &rebuilds_}) get(in, *v);
  get(in, pairs_);
  get(in, last_dt_);
  // The particles are in the cell order of the last list build, so sorting the positions of
  // that build again gives the identity and the lists come out as they were.
  fluid_grid_.sort(x_ref_.data(), y_ref_.data(), n, perm_);
  for (std::size_t k = 0; k < n; ++k)
    if (perm_[k] != k) throw std::runtime_error("checkpoint: fluid particles are not in the order of their lists");
  if (uses_wall_grid()) {
    wall_grid_.sort(wx_ref_.data(), wy_ref_.data(), nw, perm_);
    for (std::size_t k = 0; k < nw; ++k)
      if (perm_[k] != k) throw std::runtime_error("checkpoint: wall particles are not in the order of their lists");
  }
  build_lists();
  health_ = Health{};
  last_good_ = FluidParticles{};
}

std::size_t Solver::bytes_allocated() const {
  const auto& f = fluid_;
  std::size_t b = 0;
  for (const auto* v : {&f.x, &f.y, &f.vx, &f.vy, &f.rho, &f.e, &f.ax, &f.ay, &f.drho, &f.de,
                        &f.p, &f.p_over_rho2, &f.c, &vx_pred_, &vy_pred_, &rho_pred_, &mu_max_,
                        &scratch_})
    b += v->capacity() * sizeof(double);
  b += (f.id.capacity() + scratch_id_.capacity() + perm_.capacity()) * 4;
  b += fluid_fluid_.bytes() + fluid_wall_.bytes() + wall_fluid_.bytes();
  for (const auto* v : {&x_ref_, &y_ref_, &wx_ref_, &wy_ref_}) b += v->capacity() * sizeof(double);
  const auto& w = walls_;
  for (const auto* v : {&w.x0, &w.y0, &w.x, &w.y, &w.vx, &w.vy}) b += v->capacity() * sizeof(double);
  b += w.body.capacity() * 2;
  return b;
}

}  // namespace sph
