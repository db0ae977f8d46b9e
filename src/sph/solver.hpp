// The WCSPH solver: one time-stepping loop for every scene. It owns the particles, asks
// the effects the scene listed for their contributions, integrates with leap-frog and
// checks the run's health every step. It knows nothing of waves, scenes or files.
#pragma once
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "sph/effects.hpp"
#include "sph/eos.hpp"
#include "sph/neighbour_grid.hpp"
#include "sph/neighbour_list.hpp"
#include "sph/particles.hpp"

namespace sph {

enum class KernelType { CubicSpline, Gaussian, WendlandC2 };
std::string kernel_name(KernelType k);
double kernel_support_ratio(KernelType k);

// Time-step bounds (thesis, after Shao & Lo 2004, plus the force condition of
// Monaghan 1992): dt = min(courant h/(c_max + v_max), viscous h^2/nu, force sqrt(h/a_max)).
struct TimeStepControl {
  double courant = 0.25;   // Courant number [-]
  double viscous = 0.125;  // viscous diffusion number [-]
  double force = 0.25;     // force-condition coefficient [-]
  double max_dt_s = 1e-2;  // upper bound [s]
  double min_dt_s = 1e-9;  // a step below this is a collapse: the run stops as unstable [s]
};

struct Box { double xmin, ymin, xmax, ymax; };

enum class Integrator { LeapFrog, Symplectic };

struct PhysicsConfig {
  KernelType kernel = KernelType::CubicSpline;
  double spacing_m = 0.0;           // initial particle spacing dx
  double smoothing_length_m = 0.0;  // h
  TaitEOS eos;
  std::optional<Gravity> gravity;
  std::optional<ArtificialViscosity> artificial_viscosity;
  std::optional<LaminarViscosity> laminar_viscosity;   // exclusive with artificial_viscosity
  std::optional<DensityDiffusion> density_diffusion;
  std::optional<SpongeLayer> sponge;
  std::optional<LennardJonesWall> lennard_jones_wall;
  std::optional<DummyParticleWalls> dummy_walls;  // needs wall layers covering the support
  std::optional<ParticleShifting> shifting;
  bool energy = false;              // integrate the energy equation
  Integrator integrator = Integrator::LeapFrog;
  TimeStepControl time_step;
  // Verlet-list skin as a fraction of the kernel support: the lists are rebuilt when some pair
  // may have moved this far closer since the last build (neighbour_list.hpp).
  double neighbour_skin_ratio = 0.1;
  double max_density_deviation = 0.2;  // |rho/rho0 - 1| beyond this stops the run
  Box domain{};                     // a fluid particle outside it has left the tank

  // Names of what runs: the scheme itself, the kernel, then each optional effect.
  std::vector<std::string> effect_names() const;
};

// Prescribed rigid motion of a wall body: displacement from rest and velocity at time t.
struct RigidState { double dx = 0, dy = 0, vx = 0, vy = 0, ax = 0, ay = 0; };
using BodyMotion = std::function<RigidState(double t)>;

struct TimeStepInfo {
  double dt = 0, courant = 0, viscous = 0, force = 0;  // the bound each condition gives [s]
};

struct Health {
  bool ok = true;
  std::string quantity;   // what failed: "non-finite state", "density", "left the tank", "time step"
  std::string detail;     // a sentence for the user
  long step = 0;
  double time_s = 0;
  std::int64_t particle = -1;  // particle id, or -1
  double value = 0;
};

class Solver {
 public:
  // motions[b] moves wall body b; an empty function (or a missing entry) keeps it fixed.
  Solver(PhysicsConfig config, FluidParticles fluid, WallParticles walls,
         std::vector<BodyMotion> motions);

  // Advances one leap-frog step of length min(time-step bound, dt_limit). Returns health.
  const Health& step(double dt_limit = 1e300);

  // Settling before the run proper: steps for `duration_s` with the walls at rest and the
  // fluid velocities relaxed by exp(-dt / timescale_s) each step, so the lattice finds the
  // discrete equilibrium that the kernel deficiency at walls and surface implies. The
  // clock and step count are then reset to zero; rates and state stay as they are.
  const Health& settle(double duration_s, double timescale_s);

  double time() const { return time_; }
  long steps() const { return steps_; }
  long settle_steps() const { return settle_steps_; }
  const FluidParticles& fluid() const { return fluid_; }
  const WallParticles& walls() const { return walls_; }
  const PhysicsConfig& config() const { return config_; }
  const Health& health() const { return health_; }
  const TimeStepInfo& last_time_step() const { return last_dt_; }
  TimeStepInfo time_step_bound() const;  // from the rates at the current level
  // Largest |rho/rho0 - 1| seen at the end of any step so far (and at t = 0).
  double max_density_deviation_seen() const { return max_dev_seen_; }
  // Fluid-fluid pairs inside the kernel support in the last force evaluation.
  std::uint64_t last_pair_count() const { return pairs_; }
  // Times the particles were re-sorted and the neighbour lists rebuilt (the first build included).
  long neighbour_rebuilds() const { return rebuilds_; }
  std::size_t bytes_allocated() const;

  // Work done on the fluid by the moving walls (a paddle) since t = 0 of the solver's clock
  // (settling does none), sum over steps of the power sum_i m_i sum_k f_ik . v_k integrated as
  // the kicks apply it [J per metre of width]: the energy audit's input.
  double wall_work() const { return wall_work_J_; }

  // The fluid as it was at the start of the last step (the last state that passed the health
  // check), so a run that fails can write the last good frame. Position, velocity, density, id.
  const FluidParticles& last_good_fluid() const { return last_good_; }
  double last_good_time() const { return last_good_time_; }

  // Checkpoints: everything a step depends on (the state, the rates at the current level, the
  // positions the neighbour lists were built from, the counters). A solver built from the same
  // scene that loads it continues bit for bit as the one that saved it would have.
  void save_state(std::ostream& out) const;
  void load_state(std::istream& in);  // throws std::runtime_error if it does not fit this solver

 private:
  // Re-sorts the particles by cell and rebuilds the neighbour lists when the displacement
  // since the last build could bring a pair from beyond the list radius into the support.
  void update_neighbours(bool force = false);
  // Builds the Verlet lists from the reference positions (particles already in cell order).
  void build_lists();
  void move_walls(double t);
  void move_walls_to(double t);  // moves the walls, if any move
  void evaluate_rates_ahead(double ahead);
  void advance_leap_frog(double dt);
  void advance_symplectic(double dt);
  void compute_rates(const std::vector<double>& vx, const std::vector<double>& vy,
                     const std::vector<double>& rho);
  void check_health();
  void shift_particles(double dt);
  bool uses_wall_grid() const {
    return (config_.lennard_jones_wall || config_.dummy_walls) && walls_.size() > 0;
  }
  double damping_timescale_s_ = 0;  // > 0 only while settling

  PhysicsConfig config_;
  FluidParticles fluid_;
  WallParticles walls_;
  std::vector<BodyMotion> motions_;
  bool walls_move_ = false;
  NeighbourGrid fluid_grid_, wall_grid_;
  NeighbourList fluid_fluid_, fluid_wall_, wall_fluid_;  // Verlet lists: fluid->fluid, fluid->wall, wall->fluid
  double skin_ = 0, wall_range_ = 0;  // list skin and the wall interaction range [m]
  std::vector<double> x_ref_, y_ref_, wx_ref_, wy_ref_;  // positions at the last list build
  long rebuilds_ = 0;
  // Scratch (not state): predicted velocity and density, per-particle max |mu_ij|.
  std::vector<double> vx_pred_, vy_pred_, rho_pred_, mu_max_, rho_h_, shift_x_, shift_y_;
  // The hydrostatic density profile of the Fourtakas diffusion, tabulated once over the domain's
  // height (spacing 1e-3 dx, linear interpolation: relative error below 1e-12), so a step does
  // not pay a pow() per particle.
  std::vector<double> rho_h_table_;
  double rho_h_y0_ = 0, rho_h_inv_dy_ = 0;
  std::vector<std::uint32_t> perm_;
  std::vector<double> scratch_, scratch_wall_;  // separate, so neither is resized every step
  std::vector<std::uint32_t> scratch_id_;
  std::vector<std::uint16_t> scratch_body_;
  std::vector<RigidState> body_state_;  // each wall body's motion at the time being set
  std::vector<double> body_ax_, body_ay_;  // and its acceleration (dummy-particle walls)
  double time_ = 0;
  long steps_ = 0;
  long settle_steps_ = 0;
  double a_max_ = 0, v_max_ = 0, c_max_ = 0;  // from the last rate evaluation
  double max_dev_seen_ = 0;
  std::uint64_t pairs_ = 0;
  TimeStepInfo last_dt_;
  Health health_;
  std::vector<double> wall_power_;  // per fluid particle, per unit mass (scratch)
  double wall_power_W_ = 0;         // at the last rate evaluation [W/m]
  double wall_work_J_ = 0;
  FluidParticles last_good_;
  double last_good_time_ = 0;
};

}  // namespace sph
