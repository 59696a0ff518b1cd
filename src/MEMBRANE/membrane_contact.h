/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   MEMBRANE package: the contact law of Fazekas, Toeroek, Kertesz and Wolf,
   written once.  Every contact of the package calls these functions: the
   pair style gran/fazekas/history (and its /omp variant), and the granular
   sub-models "fazekas" used by pair_style granular, fix wall/gran,
   fix wall/gran/region and fix platen.

   normal:      F_n = max(0, kn*delta^(3/2) - gn*delta^(1/2)*vn)
                vn  = (v_i - v_j).n, n from j to i: vn < 0 when approaching,
                so damping is repulsive on approach; no attraction (clamp).
   tangential:  F_t = -kt*xi - gt_eff*v_t            (signs as in LAMMPS)
                xi  = tangential displacement, 3d lab-frame vector,
                      d xi/dt = v_t (incl. rotation), kept in the contact
                      plane by a rotation that preserves |xi|,
                |xi| <= mu*F_n/kt  (xi shortened),  |F_t| <= mu*F_n.
   gt_eff:      LITERAL: gt (the paper's explicit scheme)
                STABLE:  m_t*(1 - exp(-gt*dt/m_t))/dt, m_t = 2/7 m_eff/N:
                the dashpot integrated exactly over one step for the
                contact's effective tangential mass of two rotating solid
                spheres (N = 1); it never reverses the relative tangential
                velocity of the two bodies within a step, whatever
                gt*dt/m_eff is.  N > 1: a body's inertia shared among N
                contacts (a grain in a packing, tangential_damping()).
                BODY:    the same with 1/m_t = w_i + w_j, w = n*(7/2)/m for a
                body with n contacts (fix MEMBRANE_CONTACTS): the dashpots
                of all of a body's contacts together take out at most its
                own contact-point velocity in a step, whatever its n
                (body_damping()).

   Contributing author: MEMBRANE developers
------------------------------------------------------------------------- */

#ifndef LMP_MEMBRANE_CONTACT_H
#define LMP_MEMBRANE_CONTACT_H

#include <cmath>

namespace LAMMPS_NS {
namespace MembraneContact {

  enum TangentialDamping { LITERAL = 0, STABLE = 1, BODY = 2 };

  // a solid sphere's tangential mobility at its surface times its mass,
  // m (1/m + R^2/I) = 1 + 5/2
  static constexpr double SPHERE_MOBILITY = 3.5;

  // coefficients of one type pair
  struct Coeffs {
    double kn, gn, kt, gt, mu;
  };

  // per-contact history: the 3d tangential displacement xi, then the stable
  // dashpot's coefficient cached when the contact forms (the exponential is
  // the most expensive part of the law) and the key it was computed for
  // (gt*dt*share; BODY: 1/m_t), see contact_damping() and
  // contact_damping_body().  The cache is read with fabs():
  // LAMMPS stores the partner's copy of a pair history negated.
  static constexpr int NHISTORY = 5;

  /* normal force magnitude; delta > 0 overlap, vn = v_rel . n */

  static inline double normal_force(double kn, double gn, double delta, double vn)
  {
    const double sqrtdelta = sqrt(delta);
    const double fn = sqrtdelta * (kn * delta - gn * vn);
    return fn > 0.0 ? fn : 0.0;
  }

  /* effective tangential dashpot coefficient for a step dt and the
     pair's translational effective mass meff.  share >= 1: the number of
     contacts a body shares its inertia with (STABLE only).  share = 1 is
     the exact integration for the two bodies alone; past dt ~ m_t/gt it
     gives gt_eff -> m_t/dt, each dashpot taking out its pair's whole
     relative velocity in one step; the z contacts of a grain in a packing
     act at once (explicitly), so together they take out up to ~z times
     that: the relative velocities overshoot and oscillate from step to
     step, held only by the Coulomb cap.  With share N the saturation is
     m_t/(N dt).  Every share gives gt as dt -> 0. */

  /* the dashpot gt on the tangential mass mt integrated exactly over dt:
     mt (1 - exp(-gt dt/mt))/dt, gt as dt -> 0, mt/dt past dt ~ mt/gt */

  static inline double exact_damping(double gt, double mt, double dt)
  {
    const double a = gt * dt / mt;
    if (a < 1.0e-8) return gt;
    return -mt * expm1(-a) / dt;
  }

  static inline double tangential_damping(double gt, double meff, double dt, int mode,
                                          double share = 1.0)
  {
    if (mode == LITERAL || gt == 0.0 || !(meff > 0.0)) return gt;
    return exact_damping(gt, (2.0 / 7.0) * meff / share, dt);
  }

  /* BODY: the dashpot for 1/m_t = w_i + w_j (fix MEMBRANE_CONTACTS's w, a
     body's n contacts times its mobility 7/(2m), n >= 1; a wall's w is 0).
     Every contact of body i has gt_eff dt < m_t <= 1/w_i, so its n_i
     dashpots together change its contact-point velocity by at most
     sum 7/(2 m_i) gt_eff dt |v_t| < max |v_t| in a step (a Gershgorin
     bound): the explicit dashpots cannot overshoot, however many contacts
     a body has.  Two bodies with one contact each:
     1/m_t = 7/2 (1/m_i + 1/m_j), the STABLE dashpot with tshare 1. */

  static inline double body_damping(double gt, double invmt, double dt)
  {
    if (gt == 0.0 || !(invmt > 0.0)) return gt;
    return exact_damping(gt, 1.0 / invmt, dt);
  }

  /* the effective dashpot of a contact with history h (NHISTORY values),
     from the cache or computed with meff() and cached.  The cache is valid
     while gt*dt*share is the key it was computed for.  renew != 0 (the
     callers pass update->setupflag) recomputes it whatever the key: the
     setup of every run evaluates every contact, so masses set between runs
     (set mass/density, a different rigid body or fix freeze group) and
     histories read from a restart file are taken up at the first force
     computation of the next run.  Recomputing gives the same value when
     nothing changed, so the renewal does not change results.  Masses
     changed during a run (fix adapt) reach only the contacts that form
     after the change. */

  template <class MeffFn>
  static inline double contact_damping(double gt, double dt, int mode, int renew, double *h,
                                       MeffFn meff, double share = 1.0)
  {
    if (mode == LITERAL || gt == 0.0) return gt;
    const double key = gt * dt * share;
    if (!renew && fabs(h[4]) == key) return fabs(h[3]);
    const double g = tangential_damping(gt, meff(), dt, mode, share);
    h[3] = g;
    h[4] = key;
    return g;
  }

  /* BODY's cached dashpot: h[3] the coefficient, h[4] the 1/m_t it was
     computed for; the exponential is recomputed only when the bodies'
     counts change it.  renew != 0 (a run's setup, a changed dt) recomputes
     it for the contact's own last 1/m_t: the setup's evaluation is then the
     one of the step before it, so a restarted run continues exactly, with
     counts only from the contact histories.  A new contact takes invmt. */

  static inline double contact_damping_body(double gt, double dt, int renew, double *h,
                                            double invmt)
  {
    if (gt == 0.0) return gt;
    if (renew) {
      if (h[4] != 0.0) invmt = fabs(h[4]);
    } else if (fabs(h[4]) == invmt)
      return fabs(h[3]);
    const double g = body_damping(gt, invmt, dt);
    h[3] = g;
    h[4] = invmt;
    return g;
  }

  /* shorten (a,b,c) so that k*|(a,b,c)| <= cap (to zero if cap is 0); no
     division unless it is too long.  Used for both caps of the law:
     kt*|xi| <= mu*fn and |F_t| <= mu*fn */

  static inline void cap_length(double &a, double &b, double &c, double k, double cap)
  {
    const double len2 = a * a + b * b + c * c;
    if (k * k * len2 > cap * cap) {
      const double sc = cap > 0.0 ? cap / (k * sqrt(len2)) : 0.0;
      a *= sc;
      b *= sc;
      c *= sc;
    }
  }

  /* energy stored in a contact: the Hertz spring (the integral of
     kn delta^(3/2), 2/5 kn delta^(5/2)) and the tangential spring
     1/2 kt |xi|^2 */

  static inline double elastic_energy(double kn, double kt, double delta, const double *xi)
  {
    const double en = delta > 0.0 ? 0.4 * kn * delta * delta * sqrt(delta) : 0.0;
    return en + 0.5 * kt * (xi[0] * xi[0] + xi[1] * xi[1] + xi[2] * xi[2]);
  }

  /* energy one contact dissipates in a step dt: the work the contact force
     takes from the bodies' relative motion minus what its springs store.
     Normal: (fe - fn) vn dt with fe = kn delta^(3/2) the elastic force and
     fn the clamped force (gn delta^(1/2) vn^2 dt while it is not clamped,
     fe vn dt when the clamp holds it at zero).  Tangential: -fs.(vt + wl) dt
     - kt/2 (|xi_new|^2 - |xi_old|^2) (dxi2), which is gt_eff |vt|^2 dt
     while it sticks and the Coulomb and |xi| caps' loss when it slides; wl
     is the difference between the torques' power and fs.vt that comes from
     their lever arms r - delta/2 (LAMMPS's GranularModel) against the
     velocity's lever arms r: (delta/2) (omega_i + omega_j) x n for two
     spheres.  (LAMMPS's wall contact uses r for both; for a moving wall
     body fix platen passes vn n + delta Omega_wall x n, from the reaction
     on the body acting at the sphere's centre.) */

  static inline double dissipated_energy(double fe, double fn, double vn, const double *fs,
                                         const double *vt, const double *wl, double kt, double dxi2,
                                         double dt)
  {
    const double pt = fs[0] * (vt[0] + wl[0]) + fs[1] * (vt[1] + wl[1]) + fs[2] * (vt[2] + wl[2]);
    return ((fe - fn) * vn - pt) * dt - 0.5 * kt * dxi2;
  }

  /* tangential force fs (3) from the displacement xi (3, updated in place
     when update != 0), the unit normal n, the relative tangential velocity
     at the contact point vt (3, in the plane of n), the clamped normal
     force fn and the effective dashpot coefficient gteff.  dxi2 (may be
     null) gets |xi_new|^2 - |xi_old|^2 of the update (0 without one). */

  static inline void tangential_force(double kt, double gteff, double mu, double fn,
                                      const double *n, const double *vt, double dt, int update,
                                      double *xi, double *fs, double *dxi2 = nullptr)
  {
    // work on local copies: one load and one store of the history
    double x0 = xi[0], x1 = xi[1], x2 = xi[2];
    const double fsmax = mu * fn;
    if (dxi2) *dxi2 = 0.0;
    if (update) {
      if (dxi2) *dxi2 = -(x0 * x0 + x1 * x1 + x2 * x2);
      // rotate xi into the current contact plane, keeping its length; skipped
      // when its normal component changes the force by < 1e-10 mu fn (as
      // LAMMPS's linear_history does)
      const double xin = x0 * n[0] + x1 * n[1] + x2 * n[2];
      if (fabs(xin) * kt > 1.0e-10 * fsmax) {
        const double len2 = x0 * x0 + x1 * x1 + x2 * x2;
        x0 -= xin * n[0];
        x1 -= xin * n[1];
        x2 -= xin * n[2];
        // rescale by |xi_old|/|xi_proj| = 1/sqrt(1 - t), t = xin^2/len2; for
        // the usual small turn per step the series 1 + t/2 + 3t^2/8 is exact
        // to round-off (error 5t^3/16) and saves a sqrt
        const double t = xin * xin / len2;
        double sc;
        if (t < 1.0e-6)
          sc = 1.0 + t * (0.5 + 0.375 * t);
        else {
          const double plen2 = x0 * x0 + x1 * x1 + x2 * x2;
          sc = plen2 > 0.0 ? sqrt(len2 / plen2) : 0.0;
        }
        x0 *= sc;
        x1 *= sc;
        x2 *= sc;
      }
      x0 += vt[0] * dt;
      x1 += vt[1] * dt;
      x2 += vt[2] * dt;

      // sliding: |xi| <= mu fn / kt, i.e. kt |xi| <= mu fn (no division
      // unless the contact slides)
      cap_length(x0, x1, x2, kt, fsmax);
      if (dxi2) *dxi2 += x0 * x0 + x1 * x1 + x2 * x2;
      xi[0] = x0;
      xi[1] = x1;
      xi[2] = x2;
    }

    double f0 = -kt * x0 - gteff * vt[0];
    double f1 = -kt * x1 - gteff * vt[1];
    double f2 = -kt * x2 - gteff * vt[2];

    // Coulomb: |F_t| <= mu fn
    cap_length(f0, f1, f2, 1.0, fsmax);
    fs[0] = f0;
    fs[1] = f1;
    fs[2] = f2;
  }

  /* one sphere-sphere contact, the geometry as in LAMMPS's GranularModel
     (n from j to i, relative velocity at the contact point with lever arms
     radi and radj, torque lever arms radi - delta/2 and radj - delta/2) and
     the law above.  rsq = |xi - xj|^2 < (radi + radj)^2 must hold.
     gteff is the tangential dashpot (contact_damping()).
     Output: force on i (fij, j gets -fij), torques on i and j, the normal
     force magnitude (fnout) and the tangential force (fsout, may be null).
     With en (may be null): en->elastic = the contact's stored energy after
     the step, en->dissipated += the energy it dissipated in the step (only
     when update != 0). */

  struct Energy {
    double elastic, dissipated;
  };

  static inline void pair_contact(const Coeffs &c, double gteff, double dt, int update,
                                  const double *del, double rsq, double radi, double radj,
                                  const double *vi, const double *vj, const double *omi,
                                  const double *omj, double *xi, double *fij, double *tori,
                                  double *torj, double &fnout, double *fsout, Energy *en = nullptr)
  {
    const double r = sqrt(rsq);
    // 1/r as r * (1/r^2): the division does not wait for the sqrt, the two
    // are in flight together (bench/README.md, the pair loop)
    const double rinv = r * (1.0 / rsq);
    const double delta = radi + radj - r;
    const double n[3] = {del[0] * rinv, del[1] * rinv, del[2] * rinv};

    const double vr[3] = {vi[0] - vj[0], vi[1] - vj[1], vi[2] - vj[2]};
    const double vn = vr[0] * n[0] + vr[1] * n[1] + vr[2] * n[2];
    const double wr[3] = {radi * omi[0] + radj * omj[0], radi * omi[1] + radj * omj[1],
                          radi * omi[2] + radj * omj[2]};
    // v_t at the contact point: vr - vn*n - wr x n
    const double vt[3] = {vr[0] - vn * n[0] - (wr[1] * n[2] - wr[2] * n[1]),
                          vr[1] - vn * n[1] - (wr[2] * n[0] - wr[0] * n[2]),
                          vr[2] - vn * n[2] - (wr[0] * n[1] - wr[1] * n[0])};

    const double fn = normal_force(c.kn, c.gn, delta, vn);
    double fs[3], dxi2;
    tangential_force(c.kt, gteff, c.mu, fn, n, vt, dt, update, xi, fs, en ? &dxi2 : nullptr);
    if (en) {
      en->elastic = elastic_energy(c.kn, c.kt, delta, xi);
      if (update) {
        const double h = 0.5 * delta;
        const double ws[3] = {omi[0] + omj[0], omi[1] + omj[1], omi[2] + omj[2]};
        const double wl[3] = {h * (ws[1] * n[2] - ws[2] * n[1]), h * (ws[2] * n[0] - ws[0] * n[2]),
                              h * (ws[0] * n[1] - ws[1] * n[0])};
        en->dissipated +=
            dissipated_energy(c.kn * delta * sqrt(delta), fn, vn, fs, vt, wl, c.kt, dxi2, dt);
      }
    }

    fij[0] = fn * n[0] + fs[0];
    fij[1] = fn * n[1] + fs[1];
    fij[2] = fn * n[2] + fs[2];

    // torque on i: -(n x fs) * (radi - delta/2); on j: same direction, (radj - delta/2)
    const double nxfs[3] = {n[1] * fs[2] - n[2] * fs[1], n[2] * fs[0] - n[0] * fs[2],
                            n[0] * fs[1] - n[1] * fs[0]};
    const double li = -(radi - 0.5 * delta), lj = -(radj - 0.5 * delta);
    tori[0] = li * nxfs[0];
    tori[1] = li * nxfs[1];
    tori[2] = li * nxfs[2];
    torj[0] = lj * nxfs[0];
    torj[1] = lj * nxfs[1];
    torj[2] = lj * nxfs[2];
    fnout = fn;
    if (fsout) {
      fsout[0] = fs[0];
      fsout[1] = fs[1];
      fsout[2] = fs[2];
    }
  }
}    // namespace MembraneContact
}    // namespace LAMMPS_NS

#endif
