// Particle storage, structure of arrays (one std::vector per field).
// Fluid particles carry the full WCSPH state; wall particles carry position, velocity and the
// rigid body they belong to (walls are moved by prescribed motions), and with dummy-particle
// walls the pressure, density and velocity extrapolated from the fluid.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace sph {

// v[k] <- v[perm[k]] for every k, through a scratch buffer of the same type (swapped in).
template <class T>
void apply_permutation(std::vector<T>& v, const std::vector<std::uint32_t>& perm, std::vector<T>& scratch) {
  scratch.resize(perm.size());
  for (std::size_t k = 0; k < perm.size(); ++k) scratch[k] = v[perm[k]];
  v.swap(scratch);
}

struct FluidParticles {
  // State integrated in time (leap-frog), at the current time level n.
  std::vector<double> x, y;      // position [m]
  std::vector<double> vx, vy;    // velocity [m/s]
  std::vector<double> rho;       // density [kg/m^3]
  std::vector<double> e;         // specific internal energy [J/kg]; sized only with the energy effect
  // Rates at time level n, kept as state so a step can be resumed exactly.
  std::vector<double> ax, ay;    // acceleration [m/s^2]
  std::vector<double> drho;      // density rate [kg/m^3/s]
  std::vector<double> de;        // energy rate [J/kg/s]; sized only with the energy effect
  // Per-step derived fields (recomputed from rho before each force evaluation).
  std::vector<double> p;         // pressure [Pa]
  std::vector<double> p_over_rho2;  // p / rho^2 [m^5/(kg s^2)]
  std::vector<double> c;         // local sound speed [m/s]
  // Identity that survives the reordering by cell (for output and restarts).
  std::vector<std::uint32_t> id;
  double mass = 0.0;             // per particle [kg per metre of flume width]

  std::size_t size() const { return x.size(); }
  void resize(std::size_t n, bool with_energy);
  // Reorder every field by perm (new index k holds old index perm[k]); the scratch buffers
  // are reused from step to step, so sorting allocates nothing.
  void permute(const std::vector<std::uint32_t>& perm, std::vector<double>& scratch,
               std::vector<std::uint32_t>& scratch_id);
};

struct WallParticles {
  std::vector<double> x0, y0;    // position at rest [m]
  std::vector<double> x, y;      // current position [m]
  std::vector<double> vx, vy;    // current velocity [m/s]
  std::vector<std::uint16_t> body;  // index of the rigid wall body it belongs to
  // Dummy-particle walls only (sized by the solver when the scene uses them): the pressure,
  // density and p/rho^2 extrapolated from the fluid, and the velocity the viscous terms see.
  std::vector<double> p, rho, p_over_rho2, c, vx_visc, vy_visc;
  double mass = 0.0;             // per particle, rho0 x (wall spacing)^2 [kg/m]
  std::size_t size() const { return x.size(); }
  void permute(const std::vector<std::uint32_t>& perm, std::vector<double>& scratch,
               std::vector<std::uint16_t>& scratch_body);
  void add(double px, double py, std::uint16_t b) {
    x0.push_back(px); y0.push_back(py); x.push_back(px); y.push_back(py);
    vx.push_back(0.0); vy.push_back(0.0); body.push_back(b);
  }
};

}  // namespace sph
