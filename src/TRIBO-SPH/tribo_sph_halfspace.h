/* -*- c++ -*- ----------------------------------------------------------
   TRIBO-SPH: smoothed particle hydrodynamics for sliding friction and friction heat.
   Distributed under the GNU General Public License version 2, like LAMMPS.
------------------------------------------------------------------------- */

// The surface stiffness of an isotropic elastic half-space in Fourier space: the traction
// that holds a surface displacement u(q) exp(i q.r), t(q) = K(q) u(q), for all three
// displacement components prescribed (the surface is bonded to the layer above).  The solid
// fills z < 0; z points out of it.  Inverse of the Boussinesq-Cerruti compliance (Johnson,
// Contact Mechanics, 1985, eqs. 3.19 and 3.86 transformed to Fourier space):
//   M_ab = (delta_ab - nu qa qb / q^2) / (G q),   M_zz = (1 - nu) / (G q),
//   M_az = -i (1 - 2 nu) qa / (2 G q^2) = -M_za   (a, b in x, y),
// which gives, with alpha = 4 (1 - nu) / (3 - 4 nu) and gamma = 2 (1 - 2 nu) / (3 - 4 nu),
//   K_ab = G q (delta_ab + (alpha - 1) qa qb / q^2),   K_zz = alpha G q,
//   K_az = i gamma G qa = -K_za.
// Its eigenvalues are G q (in-plane shear), 2 G q and 2 G q / (3 - 4 nu).

#ifndef LMP_TRIBO_SPH_HALFSPACE_H
#define LMP_TRIBO_SPH_HALFSPACE_H

#include <cmath>
#include <vector>

namespace LAMMPS_NS {
namespace TriboSPH {

  // K(q) of one mode: the real parts xx, yy, xy, zz and the imaginary parts xz, yz of K_xz
  // and K_yz (K_zx and K_zy are their negatives: K is Hermitian)
  struct HalfSpaceStiffness {
    double xx = 0.0, yy = 0.0, xy = 0.0, zz = 0.0, xz = 0.0, yz = 0.0;
  };

  // shear modulus G (pressure), Poisson ratio nu, wave vector (qx, qy) (1/length), q != 0.
  // nyquist_x (y): the mode lies on the grid's Nyquist line along x (y), where q_x and -q_x
  // are the same mode: the terms odd in q_x are dropped there, so that K stays the transform
  // of a real kernel (a real field keeps real forces)
  inline HalfSpaceStiffness halfspace_stiffness(double G, double nu, double qx, double qy,
                                                bool nyquist_x = false, bool nyquist_y = false)
  {
    const double q = sqrt(qx * qx + qy * qy);
    const double alpha = 4.0 * (1.0 - nu) / (3.0 - 4.0 * nu);
    const double gamma = 2.0 * (1.0 - 2.0 * nu) / (3.0 - 4.0 * nu);
    HalfSpaceStiffness k;
    k.xx = G * (q + (alpha - 1.0) * qx * qx / q);
    k.yy = G * (q + (alpha - 1.0) * qy * qy / q);
    k.xy = (nyquist_x || nyquist_y) ? 0.0 : G * (alpha - 1.0) * qx * qy / q;
    k.zz = G * alpha * q;
    k.xz = nyquist_x ? 0.0 : G * gamma * qx;
    k.yz = nyquist_y ? 0.0 : G * gamma * qy;
    return k;
  }

  // the mean (q = 0) mode: an elastic layer of the given depth on a rigid base, in uniaxial
  // strain: shear stiffness G / depth, normal stiffness (lambda + 2 G) / depth
  inline HalfSpaceStiffness halfspace_mean_stiffness(double G, double nu, double depth)
  {
    HalfSpaceStiffness k;
    k.xx = k.yy = G / depth;
    k.zz = 2.0 * G * (1.0 - nu) / (1.0 - 2.0 * nu) / depth;
    return k;
  }

  // traction t = K u of one mode, u and t complex (re, im) triples
  inline void halfspace_traction(const HalfSpaceStiffness &k, const double (*u)[2],
                                 double (*t)[2])
  {
    for (int c = 0; c < 2; c++) {
      // i * x = (-x_im, x_re): the sign of the imaginary unit's action on part c
      const double s = c == 0 ? -1.0 : 1.0;
      const int o = 1 - c;
      t[0][c] = k.xx * u[0][c] + k.xy * u[1][c] + s * k.xz * u[2][o];
      t[1][c] = k.xy * u[0][c] + k.yy * u[1][c] + s * k.yz * u[2][o];
      t[2][c] = k.zz * u[2][c] - s * (k.xz * u[0][o] + k.yz * u[1][o]);
    }
  }

  // Heat conduction into the half-space, one Fourier mode q of the surface at a time: each
  // mode's temperature below the surface obeys dT/dt = alpha (d^2T/dz^2 - q^2 T), discretised
  // in depth by finite volumes of widths w_j (j = 0..nz-1, from the surface down; the centres
  // of volumes j-1 and j are dist_j apart, dist_0 from the surface node) on which backward
  // Euler steps; the surface node's temperature t_surf is given (the layer's), the bottom is
  // held at 0 beyond the last volume (half its width below its centre).
  struct HeatColumn {
    std::vector<double> width, dist;    // the volumes' widths, their centres' distances
    double conductivity = 0.0, capacity = 0.0;    // kappa, and rho c_p per volume
  };

  // a column that begins the depth top below the surface node (the node's own cell above
  // it), with a first volume of width w0, each next one growth times as wide
  inline HeatColumn heat_column(double conductivity, double capacity, double top, double w0,
                                double growth, int nz)
  {
    HeatColumn c;
    c.conductivity = conductivity;
    c.capacity = capacity;
    double w = w0;
    for (int j = 0; j < nz; j++) {
      c.width.push_back(w);
      c.dist.push_back(j == 0 ? top + 0.5 * w0 : 0.5 * (c.width[j - 1] + w));
      w *= growth;
    }
    return c;
  }

  // one step dt of mode q^2 = q2 of the column's complex temperatures t (in place, 2 per
  // volume) with the surface temperature t_surf (re, im); returns the heat flux out of the
  // surface into the column at the end of the step, kappa (t_surf - t_0) / dist_0, through
  // flux (re, im); scratch holds 2 nz values
  inline void heat_column_step(const HeatColumn &c, double q2, double dt, const double *t_surf,
                               double (*t)[2], double *scratch, double *flux)
  {
    const int nz = (int) c.width.size();
    const double k = c.conductivity;
    // the tridiagonal system: -lo_j T_{j-1} + d_j T_j - up_j T_{j+1} = C_j T_j^old / dt,
    // solved by the Thomas algorithm (real coefficients: both parts at once)
    double *cp = scratch;    // the modified upper diagonal
    double rhs_prev[2] = {0.0, 0.0};
    for (int j = 0; j < nz; j++) {
      const double lo = k / c.dist[j];
      const double up = j + 1 < nz ? k / c.dist[j + 1] : k / (0.5 * c.width[j]);
      const double cap = c.capacity * c.width[j] / dt;
      const double diag = cap + lo + up + k * q2 * c.width[j];
      double rhs[2] = {cap * t[j][0], cap * t[j][1]};
      if (j == 0) {
        rhs[0] += lo * t_surf[0];
        rhs[1] += lo * t_surf[1];
      }
      const double denom = j == 0 ? diag : diag - lo * cp[j - 1];
      cp[j] = (j + 1 < nz ? up : 0.0) / denom;
      for (int r = 0; r < 2; r++) {
        rhs[r] = (rhs[r] + (j == 0 ? 0.0 : lo * rhs_prev[r])) / denom;
        t[j][r] = rhs[r];
        rhs_prev[r] = rhs[r];
      }
    }
    for (int j = nz - 2; j >= 0; j--)
      for (int r = 0; r < 2; r++) t[j][r] += cp[j] * t[j + 1][r];
    for (int r = 0; r < 2; r++) flux[r] = k * (t_surf[r] - t[0][r]) / c.dist[0];
  }

}    // namespace TriboSPH
}    // namespace LAMMPS_NS

#endif
