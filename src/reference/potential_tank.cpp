#include "reference/potential_tank.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_spline.h>

#include <Eigen/Sparse>
#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "reference/fd_weights.hpp"

namespace reference {

// The bed as the tank uses it: y_b averaged over a raised-cosine window of half-width w,
// sampled finely and passed through a cubic spline (GSL), so y_b' and y_b'' (which the
// transformed Laplace operator needs) exist everywhere. A flat bed stays exactly flat.
class SmoothBed {
 public:
  SmoothBed(const std::function<double(double)>& raw, double half_width, double x_lo, double x_hi, double grid_step) {
    if (!raw) return;
    const double step = std::min(grid_step / 4.0, half_width > 0 ? half_width / 8.0 : grid_step / 4.0);
    const int n = std::max(8, static_cast<int>(std::ceil((x_hi - x_lo) / step)) + 1);
    std::vector<double> xs(n), ys(n);
    const int taps = 64;  // the window's quadrature (midpoint rule on a smooth window)
    for (int k = 0; k < n; ++k) {
      xs[k] = x_lo + (x_hi - x_lo) * k / (n - 1);
      if (half_width <= 0) { ys[k] = raw(xs[k]); continue; }
      double sum = 0, weights = 0;
      for (int m = 0; m < taps; ++m) {
        const double s = -half_width + (m + 0.5) * 2.0 * half_width / taps;
        const double weight = 1.0 + std::cos(std::numbers::pi * s / half_width);
        sum += weight * raw(xs[k] + s);
        weights += weight;
      }
      ys[k] = sum / weights;
    }
    if (std::all_of(ys.begin(), ys.end(), [&](double y) { return y == ys.front(); })) { level_ = ys.front(); return; }
    spline_ = gsl_spline_alloc(gsl_interp_cspline, n);
    accel_ = gsl_interp_accel_alloc();
    gsl_spline_init(spline_, xs.data(), ys.data(), n);
    x_lo_ = x_lo;
    x_hi_ = x_hi;
  }
  ~SmoothBed() {
    if (spline_) gsl_spline_free(spline_);
    if (accel_) gsl_interp_accel_free(accel_);
  }
  SmoothBed(const SmoothBed&) = delete;
  SmoothBed& operator=(const SmoothBed&) = delete;
  // Height, slope and curvature at x.
  void at(double x, double& y, double& dy, double& ddy) const {
    if (!spline_) { y = level_; dy = ddy = 0; return; }
    x = std::clamp(x, x_lo_, x_hi_);
    y = gsl_spline_eval(spline_, x, accel_);
    dy = gsl_spline_eval_deriv(spline_, x, accel_);
    ddy = gsl_spline_eval_deriv2(spline_, x, accel_);
  }

 private:
  double level_ = 0, x_lo_ = 0, x_hi_ = 0;
  gsl_spline* spline_ = nullptr;
  gsl_interp_accel* accel_ = nullptr;
};

// The Laplace solution of one state and the geometry it was solved on.
struct PotentialTank::Field {
  PaddleState paddle;
  double X = 0, span = 0, a = 0;  // piston face, L - X, d xi / dx
  std::vector<double> x, D, Dx, Dxx, yb, ybx, ybxx;  // per column
  std::vector<double> phi;  // per node (i, j), j = 0..nz (the surface row included)
  std::vector<double> eta_t, phis_t, w;  // Eulerian rates and phi_y on the surface, per column
  Eigen::SparseMatrix<double> A;
  Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> lu;  // of A or of a recent A
  bool analysed = false, factorised = false, renew = false;
  std::vector<Eigen::Triplet<double>> triplets;

  // A x = b. The surface, and with it A, moves little from one Runge-Kutta stage to the next, so
  // the LU factorisation of a recent A is kept and corrected by iterative refinement (Wilkinson;
  // Golub & Van Loan, sec. 3.5.3), x += LU^-1 (b - A x), until the residual is below 1e-12 of b:
  // a solve and a product a round against a factorisation (about ten solves' work). A fresh
  // factorisation is made when the kept one needs more than `max_rounds` rounds, and for the
  // next solve when it needed `renew_after` or more.
  Eigen::VectorXd solve(const Eigen::VectorXd& b) {
    constexpr double tolerance = 1e-12;
    constexpr int max_rounds = 20, renew_after = 12;
    if (factorised && !renew) {
      const double limit = tolerance * b.norm();
      Eigen::VectorXd x = lu.solve(b);
      for (int round = 1; round <= max_rounds; ++round) {
        const Eigen::VectorXd r = b - A * x;
        if (r.norm() <= limit) {
          renew = round > renew_after;
          return x;
        }
        x += lu.solve(r);
      }
    }
    factorise();
    return lu.solve(b);
  }
  void factorise() {
    if (!analysed) {
      lu.analyzePattern(A);
      analysed = true;
    }
    lu.factorize(A);
    if (lu.info() != Eigen::Success)
      throw std::runtime_error("reference tank: the Laplace system cannot be solved (" + lu.lastErrorMessage() + ")");
    factorised = true;
    renew = false;
  }
};

namespace {
// The stencil of `count` consecutive nodes around index i on [0, n): centred where it fits,
// shifted against the ends.
int stencil_start(int i, int count, int n) { return std::clamp(i - count / 2, 0, n - count); }
}  // namespace

PotentialTank::PotentialTank(const TankSetup& s) : setup_(s), field_(std::make_unique<Field>()) {
  if (s.length_m <= 0 || s.still_level_m <= 0) throw std::invalid_argument("reference tank: length and depth must be positive");
  if (s.order < 2 || s.order % 2 != 0) throw std::invalid_argument("reference tank: the finite-difference order must be even and >= 2");
  if (s.layers < s.order) throw std::invalid_argument("reference tank: at least `order` layers are needed");
  if (s.periodic && s.paddle) throw std::invalid_argument("reference tank: a periodic tank has no paddle");
  if (!s.periodic && s.cells % 2 != 0) throw std::invalid_argument("reference tank: an even number of cells is needed");
  if (s.cells < s.order + 2) throw std::invalid_argument("reference tank: too few cells for the stencils");
  nx_ = s.periodic ? s.cells : s.cells + 1;
  nz_ = s.layers;  // unknown rows j = 0..layers - 1; row `layers` is the surface
  xi_.resize(nx_);
  for (int i = 0; i < nx_; ++i) xi_[i] = static_cast<double>(i) / s.cells;
  sigma_.resize(nz_ + 1);
  // Evenly spaced: nodes clustered towards the surface (sigma = sin(pi j / 2 nz)) made the surface
  // evolution unstable beyond 12 layers at 4th order (measured), as one-sided stencils over
  // strongly uneven spacing make the discrete Dirichlet-to-Neumann operator non-normal.
  for (int j = 0; j <= nz_; ++j) sigma_[j] = static_cast<double>(j) / nz_;
  const int count = s.order + 1;
  sx_.resize(nx_);
  for (int i = 0; i < nx_; ++i) {
    Stencil& st = sx_[i];
    std::vector<double> nodes;
    if (s.periodic) {
      for (int k = -s.order / 2; k <= s.order / 2; ++k) {
        st.at.push_back(((i + k) % nx_ + nx_) % nx_);
        nodes.push_back(xi_[i] + static_cast<double>(k) / s.cells);
      }
    } else {
      const int start = stencil_start(i, count, nx_);
      for (int k = start; k < start + count; ++k) { st.at.push_back(k); nodes.push_back(xi_[k]); }
    }
    const auto w = fd_weights(xi_[i], nodes, 2);
    st.d1 = w[1];
    st.d2 = w[2];
  }
  ss_.resize(nz_ + 1);
  for (int j = 0; j <= nz_; ++j) {
    Stencil& st = ss_[j];
    std::vector<double> nodes;
    const int start = stencil_start(j, count, nz_ + 1);
    for (int k = start; k < start + count; ++k) { st.at.push_back(k); nodes.push_back(sigma_[k]); }
    const auto w = fd_weights(sigma_[j], nodes, 2);
    st.d1 = w[1];
    st.d2 = w[2];
  }
  quadrature_.assign(nx_, 1.0 / s.cells);
  if (!s.periodic)  // Simpson's rule
    for (int i = 0; i < nx_; ++i)
      quadrature_[i] = (i == 0 || i == nx_ - 1 ? 1.0 : (i % 2 ? 4.0 : 2.0)) / (3.0 * s.cells);
  const double travel = 0.25 * s.length_m;  // room for the piston to move back (beyond: level bed)
  bed_ = std::make_unique<SmoothBed>(s.bed_height, s.bed_smoothing_m, -travel - s.bed_smoothing_m,
                                     s.length_m + s.bed_smoothing_m, s.length_m / s.cells);
  eta_.assign(nx_, 0.0);
  phi_.assign(nx_, 0.0);
  for (int i = 0; i < nx_; ++i) {
    double y, dy, ddy;
    bed_->at(xi_[i] * s.length_m, y, dy, ddy);
    still_potential_energy_ += quadrature_[i] * s.length_m * (s.still_level_m * s.still_level_m - y * y);
    if (y >= s.still_level_m) throw std::invalid_argument("reference tank: the bed reaches the still surface (a dry bed is not modelled)");
  }
}

PotentialTank::~PotentialTank() = default;

PaddleState PotentialTank::paddle() const { return setup_.paddle ? setup_.paddle(t_) : PaddleState{}; }

double PotentialTank::bed_at(double x) const {
  double y, dy, ddy;
  bed_->at(x, y, dy, ddy);
  return y;
}

std::vector<double> PotentialTank::node_x() const {
  const PaddleState p = paddle();
  std::vector<double> x(nx_);
  for (int i = 0; i < nx_; ++i) x[i] = p.x + xi_[i] * (setup_.length_m - p.x);
  return x;
}

void PotentialTank::set_state(double t, std::vector<double> eta, std::vector<double> phi) {
  if (eta.size() != static_cast<std::size_t>(nx_) || phi.size() != static_cast<std::size_t>(nx_))
    throw std::invalid_argument("reference tank: the state must have one value per surface node");
  t_ = t;
  eta_ = std::move(eta);
  phi_ = std::move(phi);
}

// Sets the geometry of the state (eta at time t) the Laplace problem is solved on.
void PotentialTank::set_geometry(double t, const std::vector<double>& eta) {
  Field& f = *field_;
  const TankSetup& s = setup_;
  f.paddle = s.paddle ? s.paddle(t) : PaddleState{};
  f.X = s.periodic ? 0.0 : f.paddle.x;
  f.span = s.length_m - f.X;
  f.a = 1.0 / f.span;
  f.x.resize(nx_); f.D.resize(nx_); f.Dx.resize(nx_); f.Dxx.resize(nx_);
  f.yb.resize(nx_); f.ybx.resize(nx_); f.ybxx.resize(nx_);
  for (int i = 0; i < nx_; ++i) {
    f.x[i] = f.X + xi_[i] * f.span;
    bed_->at(f.x[i], f.yb[i], f.ybx[i], f.ybxx[i]);
    double e1 = 0, e2 = 0;
    const Stencil& st = sx_[i];
    for (std::size_t k = 0; k < st.at.size(); ++k) { e1 += st.d1[k] * eta[st.at[k]]; e2 += st.d2[k] * eta[st.at[k]]; }
    f.D[i] = s.still_level_m + eta[i] - f.yb[i];
    f.Dx[i] = f.a * e1 - f.ybx[i];
    f.Dxx[i] = f.a * f.a * e2 - f.ybxx[i];
  }
}

// The transformed Laplace problem on the current geometry (Engsig-Karup et al. 2009, eq. 11 in 2-D):
// interior a^2 f_xixi + 2 a sigma_x f_xisigma + (sigma_x^2 + 1/D^2) f_sigmasigma + sigma_xx f_sigma = 0,
// sigma_x = -(y_b' + sigma D')/D, sigma_xx = -(y_b'' + sigma D'')/D - 2 sigma_x D'/D (D = d + eta - y_b,
// primes d/dx); bed f_y - y_b' f_x = 0; walls f_x = wall_value(i, j) (the piston's column i = 0);
// surface f = surface[i] (Dirichlet, onto the right-hand side). With `matrix`, the matrix's
// triplets too (the same for phi and phi_t: only the right-hand side differs).
Eigen::VectorXd PotentialTank::assemble(const std::vector<double>& surface, const std::function<double(int, int)>& wall_value,
                                        bool matrix) {
  Field& f = *field_;
  const int n = nx_ * nz_;
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n);
  if (matrix) {
    f.triplets.clear();
    f.triplets.reserve(static_cast<std::size_t>(n) * (setup_.order + 1) * (setup_.order + 2));
  }
  auto add = [&](int row, int p, int q, double c) {
    if (q == nz_) rhs[row] -= c * surface[p];
    else if (matrix) f.triplets.emplace_back(row, unknown(p, q), c);
  };
  const bool walls = !setup_.periodic;
  for (int i = 0; i < nx_; ++i) {
    const Stencil& sx = sx_[i];
    const bool wall = walls && (i == 0 || i == nx_ - 1);
    for (int j = 0; j < nz_; ++j) {
      const int row = unknown(i, j);
      const Stencil& sz = ss_[j];
      const double D = f.D[i], sig = sigma_[j];
      const double sig_x = -(f.ybx[i] + sig * f.Dx[i]) / D;
      if (wall) {
        for (std::size_t k = 0; k < sx.at.size(); ++k) add(row, sx.at[k], j, f.a * sx.d1[k]);
        for (std::size_t m = 0; m < sz.at.size(); ++m) add(row, i, sz.at[m], sig_x * sz.d1[m]);
        rhs[row] += wall_value(i, j);
      } else if (j == 0) {  // (1 + y_b'^2)/D f_sigma - y_b' a f_xi = 0 (sigma_x = -y_b'/D there)
        for (std::size_t m = 0; m < sz.at.size(); ++m) add(row, i, sz.at[m], (1.0 + f.ybx[i] * f.ybx[i]) / D * sz.d1[m]);
        for (std::size_t k = 0; k < sx.at.size(); ++k) add(row, sx.at[k], 0, -f.ybx[i] * f.a * sx.d1[k]);
      } else {
        const double sig_xx = -(f.ybxx[i] + sig * f.Dxx[i]) / D - 2.0 * sig_x * f.Dx[i] / D;
        for (std::size_t k = 0; k < sx.at.size(); ++k) add(row, sx.at[k], j, f.a * f.a * sx.d2[k]);
        for (std::size_t k = 0; k < sx.at.size(); ++k)
          for (std::size_t m = 0; m < sz.at.size(); ++m)
            add(row, sx.at[k], sz.at[m], 2.0 * f.a * sig_x * sx.d1[k] * sz.d1[m]);
        for (std::size_t m = 0; m < sz.at.size(); ++m)
          add(row, i, sz.at[m], (sig_x * sig_x + 1.0 / (D * D)) * sz.d2[m] + sig_xx * sz.d1[m]);
      }
    }
  }
  return rhs;
}

// phi on every node for the state (eta, phis) at time t; the matrix is kept for phi_t.
void PotentialTank::solve_laplace(double t, const std::vector<double>& eta, const std::vector<double>& phis) {
  set_geometry(t, eta);
  Field& f = *field_;
  const double u = f.paddle.u;
  const Eigen::VectorXd rhs = assemble(phis, [u](int i, int) { return i == 0 ? u : 0.0; }, true);
  const int n = nx_ * nz_;
  f.A.resize(n, n);
  f.A.setFromTriplets(f.triplets.begin(), f.triplets.end());
  f.phi = unpack(f.solve(rhs), phis);
}

std::vector<double> PotentialTank::unpack(const Eigen::VectorXd& sol, const std::vector<double>& surface) const {
  std::vector<double> all(static_cast<std::size_t>(nx_) * (nz_ + 1));
  for (int i = 0; i < nx_; ++i) {
    for (int j = 0; j < nz_; ++j) all[i * (nz_ + 1) + j] = sol[unknown(i, j)];
    all[i * (nz_ + 1) + nz_] = surface[i];
  }
  return all;
}

PotentialTank::Rates PotentialTank::rates(double t, const std::vector<double>& eta, const std::vector<double>& phis) {
  solve_laplace(t, eta, phis);
  Field& f = *field_;
  const TankSetup& s = setup_;
  Rates r;
  r.deta.resize(nx_); r.dphi.resize(nx_);
  f.eta_t.resize(nx_); f.w.resize(nx_); f.phis_t.resize(nx_);
  const Stencil& top = ss_[nz_];
  // The absorber's damping nu(x), and the damped elevation's nu-weighted mean: the kinematic
  // condition damps eta - mean, so the absorber takes energy but no water (damping eta itself
  // drains a nonlinear wave's positive mean and lowers the still level).
  std::vector<double> nu(nx_, 0.0);
  double nu_eta = 0, nu_sum = 0;
  if (s.absorber_length_m > 0)
    for (int i = 0; i < nx_; ++i) {
      if (f.x[i] <= s.absorber_start_m) continue;
      const double q = std::min(1.0, (f.x[i] - s.absorber_start_m) / s.absorber_length_m);
      nu[i] = s.absorber_strength_per_s * q * q * (3.0 - 2.0 * q);
      nu_eta += quadrature_[i] * nu[i] * eta[i];
      nu_sum += quadrature_[i] * nu[i];
    }
  const double damped_mean = nu_sum > 0 ? nu_eta / nu_sum : 0.0;
  for (int i = 0; i < nx_; ++i) {
    double ps = 0;
    for (std::size_t m = 0; m < top.at.size(); ++m) ps += top.d1[m] * f.phi[i * (nz_ + 1) + top.at[m]];
    const double w = ps / f.D[i];
    double ex = 0, px = 0;
    const Stencil& st = sx_[i];
    for (std::size_t k = 0; k < st.at.size(); ++k) { ex += st.d1[k] * eta[st.at[k]]; px += st.d1[k] * phis[st.at[k]]; }
    ex *= f.a;
    px *= f.a;
    const double slope2 = 1.0 + ex * ex;
    const double eta_t = -ex * px + w * slope2;                                     // kinematic
    const double phis_t = -s.g_mps2 * eta[i] - 0.5 * px * px + 0.5 * w * w * slope2;  // dynamic (p = 0)
    const double x_t = s.periodic ? 0.0 : f.paddle.u * (1.0 - xi_[i]);  // the node's own speed
    f.w[i] = w;
    f.eta_t[i] = eta_t;
    f.phis_t[i] = phis_t;
    r.deta[i] = eta_t + x_t * ex - nu[i] * (eta[i] - damped_mean);
    r.dphi[i] = phis_t + x_t * px - nu[i] * phis[i];
  }
  return r;
}

void PotentialTank::step(double dt) {
  const std::size_t n = eta_.size();
  std::vector<double> e(n), p(n), se(n, 0.0), sp(n, 0.0);
  const double c[4] = {0.0, 0.5, 0.5, 1.0}, b[4] = {1.0 / 6, 1.0 / 3, 1.0 / 3, 1.0 / 6};
  Rates k;
  for (int stage = 0; stage < 4; ++stage) {
    for (std::size_t i = 0; i < n; ++i) {
      e[i] = eta_[i] + (stage ? c[stage] * dt * k.deta[i] : 0.0);
      p[i] = phi_[i] + (stage ? c[stage] * dt * k.dphi[i] : 0.0);
    }
    k = rates(t_ + c[stage] * dt, e, p);
    for (std::size_t i = 0; i < n; ++i) { se[i] += b[stage] * k.deta[i]; sp[i] += b[stage] * k.dphi[i]; }
  }
  for (std::size_t i = 0; i < n; ++i) { eta_[i] += dt * se[i]; phi_[i] += dt * sp[i]; }
  t_ += dt;
}

namespace {
// Lagrange weights of the `count` nodes nearest z among sorted nodes (or wrapped, periodic).
void nearest_weights(double z, const std::vector<double>& nodes, int count, bool periodic, double period,
                     std::vector<int>& at, std::vector<double>& w) {
  const int n = static_cast<int>(nodes.size());
  at.clear();
  std::vector<double> pos;
  if (periodic) {
    const double h = period / n;
    const int near = static_cast<int>(std::floor(z / h));
    for (int k = near - count / 2 + 1; k <= near + count / 2; ++k) {
      at.push_back(((k % n) + n) % n);
      pos.push_back(k * h);
    }
  } else {
    const int upper = static_cast<int>(std::upper_bound(nodes.begin(), nodes.end(), z) - nodes.begin());
    const int start = std::clamp(upper - count / 2, 0, n - count);
    for (int k = start; k < start + count; ++k) { at.push_back(k); pos.push_back(nodes[k]); }
  }
  w = fd_weights(z, pos, 0)[0];
}
}  // namespace

double PotentialTank::elevation_at(double x) const {
  const PaddleState p = paddle();
  const double X = setup_.periodic ? 0.0 : p.x;
  double xi = (x - X) / (setup_.length_m - X);
  if (setup_.periodic) xi -= std::floor(xi);
  std::vector<int> at;
  std::vector<double> w;
  nearest_weights(xi, xi_, setup_.order + 2, setup_.periodic, 1.0, at, w);
  double e = 0;
  for (std::size_t k = 0; k < at.size(); ++k) e += w[k] * eta_[at[k]];
  return e;
}

std::vector<PotentialTank::Kinematics> PotentialTank::kinematics_at(const std::vector<std::pair<double, double>>& points) {
  std::vector<Kinematics> out(points.size());
  if (points.empty()) return out;
  rates(t_, eta_, phi_);
  Field& f = *field_;
  const TankSetup& s = setup_;
  const int rows = nz_ + 1;
  // u, v and phi_y y on every node, then phi_t from a second solve with the same matrix:
  // Dirichlet phi_t = phis_t - w eta_t on the surface (Eulerian rates), phi_t,n = 0 on the fixed
  // walls and bed, and on the piston d/dt of phi_x(X(t), y, t) = U: phi_tx = A - U phi_xx = A + U phi_yy.
  std::vector<double> u(f.phi.size()), v(f.phi.size()), phiyy(f.phi.size());
  for (int i = 0; i < nx_; ++i)
    for (int j = 0; j < rows; ++j) {
      double dxi = 0, ds = 0, dss = 0;
      for (std::size_t k = 0; k < sx_[i].at.size(); ++k) dxi += sx_[i].d1[k] * f.phi[sx_[i].at[k] * rows + j];
      for (std::size_t m = 0; m < ss_[j].at.size(); ++m) {
        ds += ss_[j].d1[m] * f.phi[i * rows + ss_[j].at[m]];
        dss += ss_[j].d2[m] * f.phi[i * rows + ss_[j].at[m]];
      }
      const double sxc = -(f.ybx[i] + sigma_[j] * f.Dx[i]) / f.D[i];
      u[i * rows + j] = f.a * dxi + sxc * ds;
      v[i * rows + j] = ds / f.D[i];
      phiyy[i * rows + j] = dss / (f.D[i] * f.D[i]);
    }
  std::vector<double> surface_phit(nx_);
  for (int i = 0; i < nx_; ++i) surface_phit[i] = f.phis_t[i] - f.w[i] * f.eta_t[i];
  const double pa = f.paddle.a, pu = f.paddle.u;
  const std::vector<double> phit = unpack(
      f.solve(assemble(surface_phit, [&](int i, int j) { return i == 0 ? pa + pu * phiyy[j] : 0.0; }, false)),
      surface_phit);
  for (std::size_t k = 0; k < points.size(); ++k) {
    const double x = points[k].first, y = points[k].second;
    double xi = (x - f.X) / f.span;
    if (s.periodic) xi -= std::floor(xi);
    if (!s.periodic && (xi < 0 || xi > 1)) continue;
    std::vector<int> at, atz;
    std::vector<double> w, wz;
    nearest_weights(xi, xi_, s.order + 2, s.periodic, 1.0, at, w);
    double eta = 0;
    for (std::size_t c = 0; c < at.size(); ++c) eta += w[c] * eta_[at[c]];
    const double yb = bed_at(x), D = s.still_level_m + eta - yb;
    const double sig = (y - yb) / D;
    if (sig < 0 || sig > 1) continue;
    nearest_weights(sig, sigma_, s.order + 2, false, 1.0, atz, wz);
    Kinematics kin;
    double pt = 0;
    for (std::size_t c = 0; c < at.size(); ++c)
      for (std::size_t m = 0; m < atz.size(); ++m) {
        const std::size_t node = static_cast<std::size_t>(at[c]) * rows + atz[m];
        kin.u += w[c] * wz[m] * u[node];
        kin.v += w[c] * wz[m] * v[node];
        pt += w[c] * wz[m] * phit[node];
      }
    kin.p = -s.density_kgpm3 * (pt + 0.5 * (kin.u * kin.u + kin.v * kin.v) + s.g_mps2 * (y - s.still_level_m));
    kin.in_water = true;
    out[k] = kin;
  }
  return out;
}

double PotentialTank::volume() const {
  const PaddleState p = paddle();
  const double X = setup_.periodic ? 0.0 : p.x, span = setup_.length_m - X;
  double v = 0;
  for (int i = 0; i < nx_; ++i) v += quadrature_[i] * (setup_.still_level_m + eta_[i] - bed_at(X + xi_[i] * span));
  return v * span;
}

PotentialTank::Energy PotentialTank::energy() {
  rates(t_, eta_, phi_);
  const Field& f = *field_;
  const TankSetup& s = setup_;
  Energy e;
  double kin = 0, pot = 0;
  for (int i = 0; i < nx_; ++i) {
    kin += quadrature_[i] * phi_[i] * f.eta_t[i];
    const double top = s.still_level_m + eta_[i];
    pot += quadrature_[i] * (top * top - f.yb[i] * f.yb[i]);
  }
  e.kinetic = 0.5 * s.density_kgpm3 * kin * f.span;
  if (!s.periodic && f.paddle.u != 0) {  // the piston's face: phi dphi/dn = -U phi, trapezoids in sigma
    double integral = 0;
    for (int j = 0; j < nz_; ++j)
      integral += 0.5 * (f.phi[j] + f.phi[j + 1]) * (sigma_[j + 1] - sigma_[j]);
    e.kinetic += 0.5 * s.density_kgpm3 * (-f.paddle.u) * integral * f.D[0];
  }
  e.potential = 0.5 * s.density_kgpm3 * s.g_mps2 * (pot * f.span - still_potential_energy_);
  return e;
}

double PotentialTank::max_slope() const {
  const PaddleState p = paddle();
  const double a = 1.0 / (setup_.length_m - (setup_.periodic ? 0.0 : p.x));
  double m = 0;
  for (int i = 0; i < nx_; ++i) {
    double ex = 0;
    for (std::size_t k = 0; k < sx_[i].at.size(); ++k) ex += sx_[i].d1[k] * eta_[sx_[i].at[k]];
    m = std::max(m, std::abs(a * ex));
  }
  return m;
}

double PotentialTank::min_depth() const {
  const std::vector<double> x = node_x();
  double m = 1e300;
  for (int i = 0; i < nx_; ++i) m = std::min(m, setup_.still_level_m + eta_[i] - bed_at(x[i]));
  return m;
}

}  // namespace reference
