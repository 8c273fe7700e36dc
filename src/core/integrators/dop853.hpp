#pragma once
// Dormand-Prince 8(5,3) (Hairer, Norsett & Wanner, Solving ODEs I, II.5 and
// II.10, code DOP853): twelve stages of order 8, an error estimate combining
// embedded 5th- and 3rd-order solutions, and a 7th-order continuous extension
// that costs three more evaluations, so the driver asks for it only on steps
// that hold an event or an output sample.
#include <cmath>

#include "integrators/dense.hpp"
#include "integrators/step_control.hpp"
#include "lanes.hpp"
#include "traj/vec.hpp"

namespace traj {

// The error norm of a DOP853 step: err5^2 / sqrt(err5^2 + 0.01 err3^2) with RMS
// norms scaled by atol + rtol max(|x|, |x1|), times |h| (both estimates carry
// a factor h, applied once to the combined norm); <= 1 accepts.
inline double dop853_error(double h, const StateVec& x, const StateVec& x1, const StateVec& e5, const StateVec& e3,
                           const StepControl& c) {
  const StateVec inv_scale = ((x.cwiseAbs().cwiseMax(x1.cwiseAbs()) * c.rtol).array() + c.atol).inverse();
  const double s5 = e5.cwiseProduct(inv_scale).squaredNorm();
  const double s3 = e3.cwiseProduct(inv_scale).squaredNorm();
  const double den = s5 + 0.01 * s3;
  if (den <= 0.0) return 0.0;
  return std::fabs(h) * s5 / std::sqrt(static_cast<double>(kStateDim) * den);
}

// Tolerances of each lane of an ensemble (src/core/ensemble.cpp).
struct LaneControl {
  Lanes rtol = 0.0, atol = 0.0;
};

// The same norm for each lane.
inline Lanes dop853_error(Lanes h, const LaneState& x, const LaneState& x1, const LaneState& e5, const LaneState& e3,
                          const LaneControl& c) {
  Lanes s5 = 0.0, s3 = 0.0;
  for (int i = 0; i < 8; ++i) {
    const Lanes inv_scale = 1.0 / (lane_max(lane_abs(x[i]), lane_abs(x1[i])) * c.rtol + c.atol);
    const Lanes a = e5[i] * inv_scale, b = e3[i] * inv_scale;
    s5 += a * a;
    s3 += b * b;
  }
  const Lanes den = s5 + 0.01 * s3;
  return select(den <= 0.0, Lanes(0.0), lane_abs(h) * s5 / lane_sqrt(static_cast<double>(kStateDim) * den));
}

// S: the state, StateVec (one trajectory) or LaneState (kLanes of them in
// SIMD lanes: the same stages, each lane with its own t, h and tolerances).
template <class S = StateVec>
struct Dop853T {
  static constexpr const char* kDescription =
      "Dormand-Prince 8(5,3), adaptive, 8th order, 7th-order dense output (3 extra evaluations, on demand)";
  static constexpr bool kAdaptive = true;

  // Stage times c_i and the Butcher matrix a_ij (published coefficients).
  static constexpr double c2 = 0.526001519587677318785587544488e-01;
  static constexpr double c3 = 0.789002279381515978178381316732e-01;
  static constexpr double c4 = 0.118350341907227396726757197510e+00;
  static constexpr double c5 = 0.281649658092772603273242802490e+00;
  static constexpr double c6 = 0.333333333333333333333333333333e+00;
  static constexpr double c7 = 0.25e+00;
  static constexpr double c8 = 0.307692307692307692307692307692e+00;
  static constexpr double c9 = 0.651282051282051282051282051282e+00;
  static constexpr double c10 = 0.6e+00;
  static constexpr double c11 = 0.857142857142857142857142857142e+00;
  static constexpr double c14 = 0.1e+00;
  static constexpr double c15 = 0.2e+00;
  static constexpr double c16 = 0.777777777777777777777777777778e+00;

  static constexpr double a21 = 5.26001519587677318785587544488e-2;
  static constexpr double a31 = 1.97250569845378994544595329183e-2;
  static constexpr double a32 = 5.91751709536136983633785987549e-2;
  static constexpr double a41 = 2.95875854768068491816892993775e-2;
  static constexpr double a43 = 8.87627564304205475450678981324e-2;
  static constexpr double a51 = 2.41365134159266685502369798665e-1;
  static constexpr double a53 = -8.84549479328286085344864962717e-1;
  static constexpr double a54 = 9.24834003261792003115737966543e-1;
  static constexpr double a61 = 3.7037037037037037037037037037e-2;
  static constexpr double a64 = 1.70828608729473871279604482173e-1;
  static constexpr double a65 = 1.25467687566822425016691814123e-1;
  static constexpr double a71 = 3.7109375e-2;
  static constexpr double a74 = 1.70252211019544039314978060272e-1;
  static constexpr double a75 = 6.02165389804559606850219397283e-2;
  static constexpr double a76 = -1.7578125e-2;
  static constexpr double a81 = 3.70920001185047927108779319836e-2;
  static constexpr double a84 = 1.70383925712239993810214054705e-1;
  static constexpr double a85 = 1.07262030446373284651809199168e-1;
  static constexpr double a86 = -1.53194377486244017527936158236e-2;
  static constexpr double a87 = 8.27378916381402288758473766002e-3;
  static constexpr double a91 = 6.24110958716075717114429577812e-1;
  static constexpr double a94 = -3.36089262944694129406857109825e0;
  static constexpr double a95 = -8.68219346841726006818189891453e-1;
  static constexpr double a96 = 2.75920996994467083049415600797e1;
  static constexpr double a97 = 2.01540675504778934086186788979e1;
  static constexpr double a98 = -4.34898841810699588477366255144e1;
  static constexpr double a101 = 4.77662536438264365890433908527e-1;
  static constexpr double a104 = -2.48811461997166764192642586468e0;
  static constexpr double a105 = -5.90290826836842996371446475743e-1;
  static constexpr double a106 = 2.12300514481811942347288949897e1;
  static constexpr double a107 = 1.52792336328824235832596922938e1;
  static constexpr double a108 = -3.32882109689848629194453265587e1;
  static constexpr double a109 = -2.03312017085086261358222928593e-2;
  static constexpr double a111 = -9.3714243008598732571704021658e-1;
  static constexpr double a114 = 5.18637242884406370830023853209e0;
  static constexpr double a115 = 1.09143734899672957818500254654e0;
  static constexpr double a116 = -8.14978701074692612513997267357e0;
  static constexpr double a117 = -1.85200656599969598641566180701e1;
  static constexpr double a118 = 2.27394870993505042818970056734e1;
  static constexpr double a119 = 2.49360555267965238987089396762e0;
  static constexpr double a1110 = -3.0467644718982195003823669022e0;
  static constexpr double a121 = 2.27331014751653820792359768449e0;
  static constexpr double a124 = -1.05344954667372501984066689879e1;
  static constexpr double a125 = -2.00087205822486249909675718444e0;
  static constexpr double a126 = -1.79589318631187989172765950534e1;
  static constexpr double a127 = 2.79488845294199600508499808837e1;
  static constexpr double a128 = -2.85899827713502369474065508674e0;
  static constexpr double a129 = -8.87285693353062954433549289258e0;
  static constexpr double a1210 = 1.23605671757943030647266201528e1;
  static constexpr double a1211 = 6.43392746015763530355970484046e-1;

  // Eighth-order weights b_i (nonzero for stages 1, 6..12).
  static constexpr double b1 = 5.42937341165687622380535766363e-2;
  static constexpr double b6 = 4.45031289275240888144113950566e0;
  static constexpr double b7 = 1.89151789931450038304281599044e0;
  static constexpr double b8 = -5.8012039600105847814672114227e0;
  static constexpr double b9 = 3.1116436695781989440891606237e-1;
  static constexpr double b10 = -1.52160949662516078556178806805e-1;
  static constexpr double b11 = 2.01365400804030348374776537501e-1;
  static constexpr double b12 = 4.47106157277725905176885569043e-2;

  // Third-order estimate: b - bhh on stages 1, 9 and 12.
  static constexpr double bhh1 = 0.244094488188976377952755905512e+00;
  static constexpr double bhh2 = 0.733846688281611857341361741547e+00;
  static constexpr double bhh3 = 0.220588235294117647058823529412e-01;

  // Fifth-order error weights.
  static constexpr double er1 = 0.1312004499419488073250102996e-01;
  static constexpr double er6 = -0.1225156446376204440720569753e+01;
  static constexpr double er7 = -0.4957589496572501915214079952e+00;
  static constexpr double er8 = 0.1664377182454986536961530415e+01;
  static constexpr double er9 = -0.3503288487499736816886487290e+00;
  static constexpr double er10 = 0.3341791187130174790297318841e+00;
  static constexpr double er11 = 0.8192320648511571246570742613e-01;
  static constexpr double er12 = -0.2235530786388629525884427845e-01;

  static constexpr int kEvalsPerStep = 12;  // stages 2..12 and f(t + h, x1); k1 is the previous f(x1)
  static constexpr int kDenseEvals = 3;     // stages 14..16, only for a dense output

  // One trial step of size h from (t, x) with k1 = f(t, x). Writes the
  // eighth-order solution x1 and k13 = f(t + h, x1); returns the DOP853
  // error norm err5^2 / sqrt(err5^2 + 0.01 err3^2) (RMS norms scaled by
  // atol + rtol max(|x|, |x1|)); <= 1 accepts.
  template <class Sys, class T, class Control>
  T attempt(const Sys& f, T t, const S& x, const S& k1, T h, S& x1, S& k13, const Control& c) {
    // Each stage point is (x + h * older stages) + (h a_ij) * newest stage:
    // the newest derivative enters last, outside the sum, so only one
    // multiply-add waits for it (the stages form a dependency chain).
    k1_ = k1;
    const S k2 = f(t + c2 * h, S(x + (h * a21) * k1));
    const S k3 = f(t + c3 * h, S((x + (h * a31) * k1) + (h * a32) * k2));
    const S k4 = f(t + c4 * h, S((x + (h * a41) * k1) + (h * a43) * k3));
    const S k5 = f(t + c5 * h, S((x + h * (a51 * k1 + a53 * k3)) + (h * a54) * k4));
    k6_ = f(t + c6 * h, S((x + h * (a61 * k1 + a64 * k4)) + (h * a65) * k5));
    k7_ = f(t + c7 * h, S((x + h * (a71 * k1 + a74 * k4 + a75 * k5)) + (h * a76) * k6_));
    k8_ = f(t + c8 * h, S((x + h * (a81 * k1 + a84 * k4 + a85 * k5 + a86 * k6_)) + (h * a87) * k7_));
    k9_ = f(t + c9 * h, S((x + h * (a91 * k1 + a94 * k4 + a95 * k5 + a96 * k6_ + a97 * k7_)) +
                                 (h * a98) * k8_));
    k10_ = f(t + c10 * h, S((x + h * (a101 * k1 + a104 * k4 + a105 * k5 + a106 * k6_ + a107 * k7_ +
                                             a108 * k8_)) +
                                   (h * a109) * k9_));
    k11_ = f(t + c11 * h, S((x + h * (a111 * k1 + a114 * k4 + a115 * k5 + a116 * k6_ + a117 * k7_ +
                                             a118 * k8_ + a119 * k9_)) +
                                   (h * a1110) * k10_));
    k12_ = f(t + h, S((x + h * (a121 * k1 + a124 * k4 + a125 * k5 + a126 * k6_ + a127 * k7_ +
                                       a128 * k8_ + a129 * k9_ + a1210 * k10_)) +
                             (h * a1211) * k11_));
    const S incr = b1 * k1 + b6 * k6_ + b7 * k7_ + b8 * k8_ + b9 * k9_ + b10 * k10_ +
                          b11 * k11_ + b12 * k12_;
    x1 = x + h * incr;
    const S e5 = er1 * k1 + er6 * k6_ + er7 * k7_ + er8 * k8_ + er9 * k9_ + er10 * k10_ + er11 * k11_ +
                 er12 * k12_;
    const S e3 = incr - bhh1 * k1 - bhh2 * k9_ - bhh3 * k12_;
    k13 = f(t + h, x1);
    k13_ = k13;
    return dop853_error(h, x, x1, e5, e3, c);
  }

  // Seventh-order dense output of the last step (call after an accepted
  // attempt(), before the next one): three more evaluations of f.
  template <class Sys>
  void dense(const Sys& f, double t, double h, const StateVec& x, const StateVec& x1, DenseSegment& d) const {
    constexpr double a141 = 5.61675022830479523392909219681e-2;
    constexpr double a147 = 2.53500210216624811088794765333e-1;
    constexpr double a148 = -2.46239037470802489917441475441e-1;
    constexpr double a149 = -1.24191423263816360469010140626e-1;
    constexpr double a1410 = 1.5329179827876569731206322685e-1;
    constexpr double a1411 = 8.20105229563468988491666602057e-3;
    constexpr double a1412 = 7.56789766054569976138603589584e-3;
    constexpr double a1413 = -8.298e-3;
    constexpr double a151 = 3.18346481635021405060768473261e-2;
    constexpr double a156 = 2.83009096723667755288322961402e-2;
    constexpr double a157 = 5.35419883074385676223797384372e-2;
    constexpr double a158 = -5.49237485713909884646569340306e-2;
    constexpr double a1511 = -1.08347328697249322858509316994e-4;
    constexpr double a1512 = 3.82571090835658412954920192323e-4;
    constexpr double a1513 = -3.40465008687404560802977114492e-4;
    constexpr double a1514 = 1.41312443674632500278074618366e-1;
    constexpr double a161 = -4.28896301583791923408573538692e-1;
    constexpr double a166 = -4.69762141536116384314449447206e0;
    constexpr double a167 = 7.68342119606259904184240953878e0;
    constexpr double a168 = 4.06898981839711007970213554331e0;
    constexpr double a169 = 3.56727187455281109270669543021e-1;
    constexpr double a1613 = -1.39902416515901462129418009734e-3;
    constexpr double a1614 = 2.9475147891527723389556272149e0;
    constexpr double a1615 = -9.15095847217987001081870187138e0;

    constexpr double d41 = -0.84289382761090128651353491142e+01;
    constexpr double d46 = 0.56671495351937776962531783590e+00;
    constexpr double d47 = -0.30689499459498916912797304727e+01;
    constexpr double d48 = 0.23846676565120698287728149680e+01;
    constexpr double d49 = 0.21170345824450282767155149946e+01;
    constexpr double d410 = -0.87139158377797299206789907490e+00;
    constexpr double d411 = 0.22404374302607882758541771650e+01;
    constexpr double d412 = 0.63157877876946881815570249290e+00;
    constexpr double d413 = -0.88990336451333310820698117400e-01;
    constexpr double d414 = 0.18148505520854727256656404962e+02;
    constexpr double d415 = -0.91946323924783554000451984436e+01;
    constexpr double d416 = -0.44360363875948939664310572000e+01;
    constexpr double d51 = 0.10427508642579134603413151009e+02;
    constexpr double d56 = 0.24228349177525818288430175319e+03;
    constexpr double d57 = 0.16520045171727028198505394887e+03;
    constexpr double d58 = -0.37454675472269020279518312152e+03;
    constexpr double d59 = -0.22113666853125306036270938578e+02;
    constexpr double d510 = 0.77334326684722638389603898808e+01;
    constexpr double d511 = -0.30674084731089398182061213626e+02;
    constexpr double d512 = -0.93321305264302278729567221706e+01;
    constexpr double d513 = 0.15697238121770843886131091075e+02;
    constexpr double d514 = -0.31139403219565177677282850411e+02;
    constexpr double d515 = -0.93529243588444783865713862664e+01;
    constexpr double d516 = 0.35816841486394083752465898540e+02;
    constexpr double d61 = 0.19985053242002433820987653617e+02;
    constexpr double d66 = -0.38703730874935176555105901742e+03;
    constexpr double d67 = -0.18917813819516756882830838328e+03;
    constexpr double d68 = 0.52780815920542364900561016686e+03;
    constexpr double d69 = -0.11573902539959630126141871134e+02;
    constexpr double d610 = 0.68812326946963000169666922661e+01;
    constexpr double d611 = -0.10006050966910838403183860980e+01;
    constexpr double d612 = 0.77771377980534432092869265740e+00;
    constexpr double d613 = -0.27782057523535084065932004339e+01;
    constexpr double d614 = -0.60196695231264120758267380846e+02;
    constexpr double d615 = 0.84320405506677161018159903784e+02;
    constexpr double d616 = 0.11992291136182789328035130030e+02;
    constexpr double d71 = -0.25693933462703749003312586129e+02;
    constexpr double d76 = -0.15418974869023643374053993627e+03;
    constexpr double d77 = -0.23152937917604549567536039109e+03;
    constexpr double d78 = 0.35763911791061412378285349910e+03;
    constexpr double d79 = 0.93405324183624310003907691704e+02;
    constexpr double d710 = -0.37458323136451633156875139351e+02;
    constexpr double d711 = 0.10409964950896230045147246184e+03;
    constexpr double d712 = 0.29840293426660503123344363579e+02;
    constexpr double d713 = -0.43533456590011143754432175058e+02;
    constexpr double d714 = 0.96324553959188282948394950600e+02;
    constexpr double d715 = -0.39177261675615439165231486172e+02;
    constexpr double d716 = -0.14972683625798562581422125276e+03;

    const StateVec& k1 = k1_;
    const StateVec& k13 = k13_;
    const StateVec k14 = f(t + c14 * h, StateVec(x + h * (a141 * k1 + a147 * k7_ + a148 * k8_ + a149 * k9_ +
                                                          a1410 * k10_ + a1411 * k11_ + a1412 * k12_ +
                                                          a1413 * k13)));
    const StateVec k15 = f(t + c15 * h, StateVec(x + h * (a151 * k1 + a156 * k6_ + a157 * k7_ + a158 * k8_ +
                                                          a1511 * k11_ + a1512 * k12_ + a1513 * k13 +
                                                          a1514 * k14)));
    const StateVec k16 = f(t + c16 * h, StateVec(x + h * (a161 * k1 + a166 * k6_ + a167 * k7_ + a168 * k8_ +
                                                          a169 * k9_ + a1613 * k13 + a1614 * k14 +
                                                          a1615 * k15)));
    d.set_hermite(t, h, x, k1, x1, k13);
    d.n = 8;
    d.r[4] = h * (d41 * k1 + d46 * k6_ + d47 * k7_ + d48 * k8_ + d49 * k9_ + d410 * k10_ + d411 * k11_ +
                  d412 * k12_ + d413 * k13 + d414 * k14 + d415 * k15 + d416 * k16);
    d.r[5] = h * (d51 * k1 + d56 * k6_ + d57 * k7_ + d58 * k8_ + d59 * k9_ + d510 * k10_ + d511 * k11_ +
                  d512 * k12_ + d513 * k13 + d514 * k14 + d515 * k15 + d516 * k16);
    d.r[6] = h * (d61 * k1 + d66 * k6_ + d67 * k7_ + d68 * k8_ + d69 * k9_ + d610 * k10_ + d611 * k11_ +
                  d612 * k12_ + d613 * k13 + d614 * k14 + d615 * k15 + d616 * k16);
    d.r[7] = h * (d71 * k1 + d76 * k6_ + d77 * k7_ + d78 * k8_ + d79 * k9_ + d710 * k10_ + d711 * k11_ +
                  d712 * k12_ + d713 * k13 + d714 * k14 + d715 * k15 + d716 * k16);
  }

  // Step control suited to this pair (Hairer's DOP853 defaults: no PI
  // feedback, step ratio in [1/3, 6]).
  static StepControl control(double rtol, double atol) {
    StepControl c;
    c.rtol = rtol;
    c.atol = atol;
    c.order = 8;
    c.beta = 0.0;
    c.fac_min = 0.333;
    c.fac_max = 6.0;
    return c;
  }

  // Lane l's stages into a one-trajectory stepper, for the dense output of
  // that lane's step (S = LaneState).
  void copy_lane(int l, Dop853T<StateVec>& out) const {
    out.k1_ = k1_.lane(l);
    out.k6_ = k6_.lane(l);
    out.k7_ = k7_.lane(l);
    out.k8_ = k8_.lane(l);
    out.k9_ = k9_.lane(l);
    out.k10_ = k10_.lane(l);
    out.k11_ = k11_.lane(l);
    out.k12_ = k12_.lane(l);
    out.k13_ = k13_.lane(l);
  }

 private:
  template <class>
  friend struct Dop853T;
  S k1_, k6_, k7_, k8_, k9_, k10_, k11_, k12_, k13_;
};

using Dop853 = Dop853T<>;

}  // namespace traj
