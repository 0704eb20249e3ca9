/* Fuzzy speed control of the spindle (thesis section 5.3), over the 10-bit PWM
 * registers of scenarios/spindle/scenario_fuzzy.yaml. The thesis names a fuzzy
 * controller (5.3, Fig. 5.17) but gives neither its rules nor its memberships: this
 * design is ours.
 *
 * Structure: an incremental fuzzy PI. Inputs, in encoder counts (1 count = 1.534 rad/s):
 * the error E = (r - w) / count and its change CE = E_k - E_(k-1) per 1 ms period
 * (E_(-1) = 0). Output: the torque's change dT per period; T_k = T_(k-1) + dT, held
 * inside -35..34.93 N m (the sum stops at the limit: no wind-up).
 *
 * Scaling: e = E / GE and ce = CE / GCE, both clipped to [-1, 1]; dT = GU x out.
 * Memberships, the same on e and ce: five triangles NB, NS, ZE, PS, PB peaking at
 * -1, -0.5, 0, 0.5, 1, each falling to zero at its neighbours' peaks (so the grades of
 * an input sum to one; NB and PB are full beyond the clipped ends).
 * Rules (25, output label by row e, column ce):
 *
 *          ce: NB  NS  ZE  PS  PB
 *     e  NB    NB  NB  NB  NS  ZE
 *        NS    NB  NB  NS  ZE  PS
 *        ZE    NB  NS  ZE  PS  PB
 *        PS    NS  ZE  PS  PB  PB
 *        PB    ZE  PS  PB  PB  PB
 *
 * i.e. the label index (NB = -2 .. PB = +2) of e plus that of ce, limited to +-2: push
 * harder when the error is large or growing, ease off when it is already shrinking.
 * Inference: a zero-order Sugeno system (Mamdani rules with singleton outputs NB = -1,
 * NS = -0.5, ZE = 0, PS = 0.5, PB = 1), AND by product; defuzzification by the firing-
 * weighted mean of the singletons. With these triangles and this table the surface is
 * out = e + ce wherever no corner rule fires, so near zero the law is the linear
 * incremental PI dT = kp (e_k - e_(k-1)) + ki T e_k (errors in rad/s) with
 * kp = GU / (GCE count) and ki T = GU / (GE count); the clipped inputs and the
 * saturated corners of the table
 * limit dT to GU a period when error and change agree strongly.
 *
 * Gains, from the plant J = 0.07 kg m^2, b = 0.008 N m s/rad, 35 N m, T = 1 ms:
 * - GCE = 2 counts a period. Full torque accelerates the spindle by 35 / J = 500 rad/s^2,
 *   0.33 counts a period; a true change of a count or more does not happen, but the
 *   measured speed jitters by one count between periods (1200 rpm is 81.9 counts per
 *   period). At GCE = 2 that jitter stays at ce = +-0.5, inside the linear part.
 * - kp = 5 N m per rad/s near zero (GU = kp GCE count = 15.3 N m): one count of jitter
 *   moves the torque by 7.7 N m, below the 10 N m load; the speed's pole per period,
 *   1 - T kp / J = 0.93, is well inside the unit circle with the period of delay.
 * - ki = 100 N m per rad (GE = GU / (ki T count) = 100 counts, 1460 rpm: the error axis
 *   spans the whole speed range, so only a step of the reference would reach NB/PB).
 *   J s^2 + (b + kp) s + ki gives w_n = 38 rad/s and damping 0.95: no overshoot after
 *   the ramp, and the integral takes up a load pulse within about 1 / w_n = 26 ms, the
 *   length of one 25 ms cut. */
#include "spindle_loop.h"

#define LABELS 5
#define GCE 2.0                                   /* counts per period for ce = 1 */
#define KP_NEAR 5.0                               /* N m per rad/s, the linear part */
#define KI_NEAR 100.0                             /* N m per rad, the linear part */
#define GU (KP_NEAR * GCE * SPINDLE_SPEED_PER_COUNT) /* N m per period for out = 1 */
#define GE (GU / (KI_NEAR * SPINDLE_PERIOD_S * SPINDLE_SPEED_PER_COUNT)) /* counts */

static const double label_peak[LABELS] = {-1.0, -0.5, 0.0, 0.5, 1.0};
/* Output label of rule (e label, ce label), as an index into label_peak. */
static const int rule_table[LABELS][LABELS] = {
    {0, 0, 0, 1, 2}, /* e NB */
    {0, 0, 1, 2, 3}, /* e NS */
    {0, 1, 2, 3, 4}, /* e ZE */
    {1, 2, 3, 4, 4}, /* e PS */
    {2, 3, 4, 4, 4}, /* e PB */
};

typedef struct fuzzy_pi {
  double last_error; /* counts, E_(k-1) */
  double torque;     /* N m, T_(k-1) */
} fuzzy_pi;

static double clip_unit(double x) {
  if (x > 1.0) return 1.0;
  if (x < -1.0) return -1.0;
  return x;
}

/* Grades of x (already in [-1, 1]) in the five triangles, half-width 0.5. */
static void fuzzify(double x, double grade[LABELS]) {
  int i;
  for (i = 0; i < LABELS; ++i) {
    const double distance = x > label_peak[i] ? x - label_peak[i] : label_peak[i] - x;
    grade[i] = distance < 0.5 ? 1.0 - distance / 0.5 : 0.0;
  }
}

/* The rule base's output in [-1, 1] for normalised e and ce. */
static double infer(double e, double ce) {
  double e_grade[LABELS], ce_grade[LABELS];
  double weighted = 0.0, total = 0.0;
  int i, j;
  fuzzify(e, e_grade);
  fuzzify(ce, ce_grade);
  for (i = 0; i < LABELS; ++i) {
    for (j = 0; j < LABELS; ++j) {
      const double strength = e_grade[i] * ce_grade[j];
      weighted += strength * label_peak[rule_table[i][j]];
      total += strength;
    }
  }
  return weighted / total; /* total is 1 here: the grades of each input sum to one */
}

static double fuzzy_law(void* state, const spindle_sample* m) {
  fuzzy_pi* c = (fuzzy_pi*)state;
  const double error = (m->reference - m->speed) / SPINDLE_SPEED_PER_COUNT;
  const double change = error - c->last_error;
  c->last_error = error;
  c->torque = spindle_clamp_torque(c->torque +
                                   GU * infer(clip_unit(error / GE), clip_unit(change / GCE)));
  return c->torque;
}

int main(int argc, char** argv) {
  static fuzzy_pi state;
  return spindle_run(argc, argv, "cadmus_spindle_fuzzy", fuzzy_law, &state);
}
