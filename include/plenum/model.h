/* plenum/model.h: the physics of the pendulum over a design, apart from any
 * integrator: forces, potential and energy (the paper's "Physical Model"
 * section and DESIGN.md "The physics").  SI throughout.
 *
 *     plenum_model *m = NULL;
 *     plenum_model_options mo = PLENUM_MODEL_OPTIONS_INIT;
 *     if (plenum_model_new(&m, &design, &mo) < 0) ...
 *     double e = plenum_model_energy(m, x, y, vx, vy);
 *     plenum_model_free(m);
 *
 * A model is immutable once made, so any number of threads may share it. */
#ifndef PLENUM_MODEL_H
#define PLENUM_MODEL_H

#include <stddef.h>
#include "design.h"

#ifdef __cplusplus
extern "C" {
#endif

/* physical: the jets push the cone away from each hole, with jets of
 *           finite width whose push fades in over the apex and out across
 *           the rim (docs/driven.md): a conservative, continuous field.
 * paper:    the paper's program on purpose: the force points toward the
 *           hole (defect 1 of DESIGN.md), integrated by its scheme.
 * driven:   jets of finite width, whose push fades smoothly across the
 *           cone's rim and apex, on a cone that leans with the rod, so the
 *           push depends on where the tip is and not only on the hole: a
 *           field that is not conservative (docs/driven.md). */
typedef enum { PLENUM_MODEL_PHYSICAL, PLENUM_MODEL_PAPER, PLENUM_MODEL_DRIVEN } plenum_model_kind;
const char *plenum_model_kind_to_string(plenum_model_kind k);
int plenum_model_kind_from_string(plenum_model_kind *out, const char *s);
/* The integrator a model is meant for ("verlet", "paper") and its step. */
const char *plenum_model_kind_integrator(plenum_model_kind k);
/* The step (s) a model is meant for: 1 ms for physical and driven (plain
 * velocity Verlet: their forces have no jumps), the paper's 0.05 s for
 * paper. */
double plenum_model_kind_dt(plenum_model_kind k);

typedef struct {
	plenum_model_kind kind; /* PLENUM_MODEL_PHYSICAL */
	/* Quality factor Q of a linear damping force -(m omega / Q) v, omega the
	 * small-swing angular frequency; 0 means no damping (the default, as in
	 * the paper).  plenum_design_quality gives a calibrated design's. */
	double damping_q;
	/* Pa above ambient: the plenum pressure the valve is set to; negative
	 * for the design's own (a regulated supply's pressure, or what a flow
	 * supply holds with the valve open).  -1 */
	double pressure;
} plenum_model_options;
#define PLENUM_MODEL_OPTIONS_INIT {.kind = PLENUM_MODEL_PHYSICAL, .damping_q = 0.0, .pressure = -1.0}

/* ---- the device's constants (docs/physics.md) ---- */

/* The velocity coefficient of a drilled hole: the jet's speed over the
 * ideal sqrt(2 dP / rho) (0.97-0.99 for orifices and short tubes). */
#define PLENUM_JET_CV 0.98
/* The driven model's jet (docs/driven.md): the cone's apex hangs this far
 * above the sheet, and a round jet's half-width grows by this much per unit
 * of height (the spreading rate of a turbulent round jet). */
#define PLENUM_CONE_GAP 0.005
#define PLENUM_JET_SPREAD 0.094
/* A round jet's mass flux over the hole's, per jet diameter (at the vena
 * contracta, d sqrt(Cd / Cv)) of height: its entrainment (Ricou and
 * Spalding 1961), which sets the jets' drag on the moving cone in the
 * driven model. */
#define PLENUM_JET_ENTRAIN 0.32
/* The quality factor the driven model takes when a design has no measured
 * ring-down: the quadratic air drag on the cone at a 30 mm swing
 * (docs/driven.md). */
#define PLENUM_DRIVEN_Q 400.0

/* N/m: the restoring force per metre of tip displacement of the rigid
 * pendulum, (m_rod / 2 + m_tip) g / L for small swings. */
double plenum_pendulum_stiffness(const plenum_pendulum *p, double gravity);
/* kg: the mass at the tip that has the pendulum's moment of inertia about
 * the pivot, m_rod / 3 + m_tip. */
double plenum_pendulum_effective_mass(const plenum_pendulum *p);
/* The jet coefficient C of F = C A dP phi(rho), the lateral force of one
 * hole's jet on the cone: from a calibration when the design has one,
 * else the CFD study's, PLENUM_JET_C_CFD times Cd / PLENUM_JET_CD_CFD
 * (docs/cfd.md; the control-volume estimate 2 Cd Cv sin(a) cos(a) gives
 * 0.509 at Cd 0.6, the paper's 2 sin(a) 1.0). */
double plenum_jet_coefficient(const plenum_design *d);
/* The CFD study of one jet on the cone (docs/cfd.md): C as calibrate
 * measures it, the push over A dP where the built pendulum (0.1322 N/m)
 * settles over a #32 hole at 130 Pa, 3.6 mm off it.  The default C of an
 * uncalibrated design is PLENUM_JET_C_CFD times its discharge over
 * PLENUM_JET_CD_CFD (design.h), the study's #32 hole's. */
#define PLENUM_JET_C_CFD 0.536
/* The computed push across the offset, F / (C A dP) at s = rho / r_cone
 * (either sign) and plenum pressure dp (Pa above ambient): the monotone
 * cubic through the study's points, 0 from s 1.3 on, and 1 where the
 * built pendulum settles (src/sim/profile.c). */
double plenum_jet_profile(double dp, double s);
/* The study's point k of the profile (0-12), F / (A dP) at dp and its s
 * in *s; NaN for another k. */
double plenum_jet_profile_knot(int k, double dp, double *s);
/* The share of a jet's push that reaches the cone at distance rho (m) from
 * its hole at plenum pressure dp: plenum_jet_profile.  plenum_jet_reach
 * gives the distance at which it falls to 0 (1.3 r_cone, any drill). */
double plenum_jet_share(const plenum_design *d, double dp, double rho);
double plenum_jet_reach(const plenum_design *d, double dia);
/* m^2: the design's holes' area in all. */
double plenum_design_open_area(const plenum_design *d);
/* Pa above ambient: the most the supply holds through the design's holes
 * (the valve open), or a regulated supply's pressure.  A measured
 * open-valve pressure (plenum_calibration's open) replaces the flow's:
 * the middle of its reading, carried to these holes as
 * (A_read / A)^2 by the orifice equation. */
double plenum_design_max_pressure(const plenum_design *d);
/* The quality factor Q of a calibrated design's ring-down (amplitude halved
 * in N full swings: Q^2 = (pi N / ln 2)^2 + 1/4), or 0 when it has none. */
double plenum_design_quality(const plenum_design *d);
/* The jet coefficient a static deflection implies: the tip settles where
 * the spring balances the share phi of the jet that reaches it,
 * k d = C A P phi(d), so C = k d / (A P phi(d)) (plenum_jet_share);
 * infinite for a deflection beyond the jet's reach. */
double plenum_calibration_coefficient(const plenum_design *d, const plenum_calibration *c);
/* The jet coefficients a calibration may imply: below 0.05 or above 5 no
 * jet can push (a unit slip is off by 10-100 times) and it is refused;
 * 0.3-1.2 spans the CFD study's 0.536 and the paper's 1.0, where a
 * reading typed in another unit is looked for.  (calibrate warns outside
 * the prior's span about the derived C, docs/cfd.md.) */
#define PLENUM_CALIBRATION_C_MIN 0.05
#define PLENUM_CALIBRATION_C_MAX 5.0
#define PLENUM_CALIBRATION_C_LOW 0.3
#define PLENUM_CALIBRATION_C_HIGH 1.2
/* Records calibration c in d after checking that the model can produce
 * it: the deflection must lie within the jet's reach, and the jet
 * coefficient it implies between PLENUM_CALIBRATION_C_MIN and _MAX.
 * Fails with PLENUM_EINPUT saying why. */
int plenum_design_calibrate(plenum_design *d, const plenum_calibration *c);
/* What the design is calibrated by, into buf (n bytes, cut short if need
 * be): each measurement and the C, Q and supply in use; part 1 the jet
 * and the damping, 2 the supply, 0 both, 3 both in one short line.
 * Returns buf. */
char *plenum_calibration_describe(char *buf, size_t n, const plenum_design *d, int part);
/* kappa = F / (k r_cone) of the design's mean hole at dP Pa above ambient:
 * the jet's push over the pendulum's pull at one cone radius, the number
 * that governs the motion. */
double plenum_design_kappa(const plenum_design *d, double dp);

typedef struct plenum_model plenum_model;

/* One hole as the model sees it. */
typedef struct {
	int id;          /* the design's hole id */
	double x, y;     /* m */
	double diameter; /* m, from the drill table */
	double force;    /* N, F = C A (P_plenum - P_ambient), plenum_jet_coefficient */
} plenum_model_hole;

/* Builds the model of design d (opts may be NULL for the defaults).  The
 * holes are kept in a canonical order (by x, then y, diameter, id), so the
 * order of the design's holes never changes a result.  The caller frees
 * *out with plenum_model_free.  Fails with PLENUM_EINPUT when a parameter
 * makes no physical sense (non-positive length, mass, cone radius, ...). */
int plenum_model_new(plenum_model **out, const plenum_design *d, const plenum_model_options *opts);
void plenum_model_free(plenum_model *m);

plenum_model_kind plenum_model_get_kind(const plenum_model *m);
size_t plenum_model_nholes(const plenum_model *m);
/* Hole i (0 <= i < nholes) in the canonical order. */
plenum_model_hole plenum_model_get_hole(const plenum_model *m, size_t i);
double plenum_model_cone_radius(const plenum_model *m);   /* m */
double plenum_model_mass(const plenum_model *m);          /* kg, effective at the tip */
double plenum_model_stiffness(const plenum_model *m);     /* N/m */
double plenum_model_omega(const plenum_model *m);         /* rad/s, sqrt(k / m) */
double plenum_model_period(const plenum_model *m);        /* s, 2 pi / omega */
double plenum_model_plenum_pressure(const plenum_model *m); /* Pa absolute */
double plenum_model_damping_rate(const plenum_model *m);  /* 1/s, omega / Q or 0 */

/* Acceleration (m/s^2) of the tip at (x, y) moving with (vx, vy): the
 * rigid pendulum's restoring force -(k / m) r, every jet whose cone
 * covers the tip, and damping (for the driven model, the jets' drag on the
 * moving cone too).  At a hole's centre that hole's push is zero. */
void plenum_model_accel(const plenum_model *m, double x, double y, double vx, double vy,
                        double *ax, double *ay);
/* The power (W) of the forces on the tip at (x, y) moving with (vx, vy),
 * as plenum_model_accel applies them, times the model's mass: *jets, the
 * jets' push dotted with the velocity (of either sign); *damping, what the
 * damping takes out (>= 0): the linear damping's m (omega / Q) |v|^2 and,
 * for the driven model, the jets' drag on the moving cone.  *jets is
 * exactly 0 with the air off (no pressure above ambient, or no holes), and
 * *damping with no damping and the air off.  Their difference is the rate of change of the pendulum's own
 * energy, plenum_model_pendulum_energy.  plenum_model_energy also counts
 * the jets' potential, so for the conservative models (physical, paper) it
 * changes at -*damping alone, and for driven at *jets less the part its
 * hills store, less *damping. */
void plenum_model_power(const plenum_model *m, double x, double y, double vx, double vy,
                        double *jets, double *damping);
/* The pendulum's own energy (J): kinetic plus the restoring (gravity's)
 * k |r|^2 / 2, without the jets' potential: the energy the jets and the
 * damping work on. */
double plenum_model_pendulum_energy(const plenum_model *m, double x, double y, double vx,
                                    double vy);
/* Potential energy (J) at (x, y): k |r|^2 / 2 plus each jet's cone
 * potential. */
double plenum_model_potential(const plenum_model *m, double x, double y);
/* Total energy (J): kinetic plus potential. */
double plenum_model_energy(const plenum_model *m, double x, double y, double vx, double vy);
/* Radius (m) of the disc the tip can reach with energy e: the restoring
 * potential alone bounds it, since every jet's potential is >= 0 in the
 * physical model.  In the paper model the wells deepen it by at most the
 * deepest sum of wells. */
double plenum_model_reach(const plenum_model *m, double e);
/* Does hole i's jet (canonical index) reach the tip at (x, y)?  Within its
 * support (1.3 cone radii, the computed push's last offset) for the physical model,
 * within the cone radius for the others. */
int plenum_model_hole_acts(const plenum_model *m, size_t i, double x, double y);

#ifdef __cplusplus
}
#endif
#endif
