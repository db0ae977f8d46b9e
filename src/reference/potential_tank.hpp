// A fully nonlinear potential-flow wave tank in 2-D (inviscid, irrotational, the exact
// free-surface conditions): the reference the SPH flume is measured against.
//
// Method: the sigma-transformed finite-difference tank of Engsig-Karup, Bingham & Lindberg
// (2009, J. Comput. Phys. 228; OceanWave3D), in two dimensions and with the piston as a moving
// boundary of the grid. The water between the piston's face X(t), the far wall L, the bed
// y_b(x) and the surface y = d + eta(x, t) is mapped onto the unit square,
//   xi = (x - X) / (L - X),   sigma = (y - y_b(x)) / (d + eta(x) - y_b(x)),
// Laplace's equation for phi is solved there with finite differences of a chosen order (Fornberg
// weights, the sigma nodes clustered towards the surface), and the surface evolves by Zakharov's
// form of the kinematic and dynamic conditions (Zakharov 1968; eq. 2 of Engsig-Karup et al.):
//   eta_t = -eta_x phis_x + w (1 + eta_x^2),  phis_t = -g eta - phis_x^2 / 2 + w^2 (1 + eta_x^2) / 2,
// phis = phi on the surface, w = phi_y there, written on grid points that move with the piston
// (d/dt at fixed xi adds x_t d/dx, x_t = X'(t)(1 - xi)), integrated by the classical 4-stage
// Runge-Kutta method. An absorber damps both conditions, -nu(x) (eta - its nu-weighted mean) and
// -nu(x) phis (a numerical beach, Cao, Beck & Schultz 1993, made to conserve the water's
// volume), with the SPH sponge's profile nu = nu_max s^2 (3 - 2 s) (nu_max: reference_run.cpp).
// Why this method: the flume's bed is single-valued and the scene's waves non-breaking, which
// the sigma transform needs; it gives high-order accuracy with a sparse solve per stage, an
// exact moving piston, any bed (smoothed), and costs seconds for the thesis's flumes. A
// boundary-element tank would take a vertical-faced obstacle as it is; here a submerged
// rectangle is part of the bed, its corners rounded over bed_smoothing_m.
#pragma once
#include <Eigen/Core>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace reference {

// The piston's face: displacement from rest [m], velocity [m/s], acceleration [m/s^2].
struct PaddleState { double x = 0, u = 0, a = 0; };

struct TankSetup {
  double length_m = 0;       // far wall at x = length_m; the piston's face rests at x = 0
  double still_level_m = 0;  // the still surface's height y (the bed's heights are from y = 0)
  double g_mps2 = 9.81;
  double density_kgpm3 = 1000.0;
  std::function<double(double)> bed_height;  // y_b(x) as given (kinks allowed); empty: flat at 0
  double bed_smoothing_m = 0;  // y_b is averaged over +- this (a raised-cosine window) before use
  std::function<PaddleState(double)> paddle;  // empty: a fixed wall at x = 0
  bool periodic = false;     // x periodic over [0, length_m): no walls, no paddle (tests)
  double absorber_start_m = 0, absorber_length_m = 0, absorber_strength_per_s = 0;
  int cells = 200;           // grid intervals along x (even: Simpson's rule for volume and energy)
  int layers = 12;           // grid intervals from bed to surface
  int order = 4;             // finite-difference order (stencils of order + 1 points)
};

class SmoothBed;

class PotentialTank {
 public:
  explicit PotentialTank(const TankSetup& setup);
  ~PotentialTank();
  PotentialTank(const PotentialTank&) = delete;
  PotentialTank& operator=(const PotentialTank&) = delete;

  const TankSetup& setup() const { return setup_; }
  double time() const { return t_; }
  // The surface nodes' x now [m] (they move with the piston), and the state on them.
  std::vector<double> node_x() const;
  const std::vector<double>& eta() const { return eta_; }
  const std::vector<double>& surface_potential() const { return phi_; }
  // Sets the state on the nodes at time t (an initial wave): elevation and surface potential.
  void set_state(double t, std::vector<double> eta, std::vector<double> surface_potential);
  double bed_at(double x) const;  // the smoothed bed the tank uses [m]

  void step(double dt);  // one Runge-Kutta step

  PaddleState paddle() const;
  double elevation_at(double x) const;  // eta at x (interpolated, order + 2 nodes) [m]
  // Velocity and pressure at (x, y) now: u, v [m/s], p [Pa] (Bernoulli, p = 0 on the surface).
  struct Kinematics { double u = 0, v = 0, p = 0; bool in_water = false; };
  std::vector<Kinematics> kinematics_at(const std::vector<std::pair<double, double>>& points);
  double volume() const;  // water per metre of width [m^2]
  // Energy per metre of width [J/m]: kinetic (1/2 rho the surface and paddle integrals of phi
  // dphi/dn) and potential relative to the still water at rest.
  struct Energy { double kinetic = 0, potential = 0; double total() const { return kinetic + potential; } };
  Energy energy();
  // The steepest surface slope |eta_x| and the thinnest water column now (health).
  double max_slope() const;
  double min_depth() const;

 private:
  struct Rates { std::vector<double> deta, dphi; };  // d/dt at the (moving) nodes
  Rates rates(double t, const std::vector<double>& eta, const std::vector<double>& phi);
  void set_geometry(double t, const std::vector<double>& eta);
  Eigen::VectorXd assemble(const std::vector<double>& surface, const std::function<double(int, int)>& wall_value, bool matrix);
  void solve_laplace(double t, const std::vector<double>& eta, const std::vector<double>& phi);
  std::vector<double> unpack(const Eigen::VectorXd& solution, const std::vector<double>& surface) const;
  int unknown(int i, int j) const { return i * nz_ + j; }

  TankSetup setup_;
  std::unique_ptr<SmoothBed> bed_;
  int nx_ = 0, nz_ = 0;  // columns of nodes; unknown rows per column (the surface row is known)
  std::vector<double> xi_, sigma_;
  struct Stencil { std::vector<int> at; std::vector<double> d1, d2; };
  std::vector<Stencil> sx_, ss_;  // per column (xi), per row (sigma)
  std::vector<double> quadrature_;  // Simpson (or periodic trapezoid) weights in xi
  double still_potential_energy_ = 0;
  double t_ = 0;
  std::vector<double> eta_, phi_;
  // The last Laplace solution and the geometry it was solved on, for kinematics and energy.
  struct Field;
  std::unique_ptr<Field> field_;
};

}  // namespace reference
