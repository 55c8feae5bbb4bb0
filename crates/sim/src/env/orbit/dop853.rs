//! Dormand–Prince 8(5,3) explicit Runge–Kutta integrator with Hairer's step-size control
//! and the 7th-order dense output (SPEC §7 "orbit propagation for long runs"; issue 5).
//!
//! Method: J. R. Dormand & P. J. Prince, "High order embedded Runge–Kutta formulae",
//! J. Comput. Appl. Math. 7 (1981); implementation and coefficients as in E. Hairer,
//! S. P. Nørsett, G. Wanner, *Solving Ordinary Differential Equations I*, 2nd ed.,
//! Springer 1993, §II.5 and §II.10, code `DOP853` (Hairer & Wanner, Université de Genève,
//! <https://www.unige.ch/~hairer/software.html>; the coefficients below are those of its
//! C translation `dop853.c`, identical to SciPy's `scipy/integrate/_ivp/dop853_coefficients.py`).
//!
//! - 12 stages per step, order 8; the error estimate blends the 5th- and 3rd-order embedded
//!   formulas, `err = |h| e₅² / √(n (e₅² + 0.01 e₃²))` (Hairer's `err`/`err2` combination);
//! - step control `h_new = h / max(1/f_max, min(1/f_min, err^{1/8} / safety))` with
//!   `safety = 0.9`, `f_min = 0.333`, `f_max = 6`, no Lund stabilisation (β = 0, DOP853's
//!   default); after a rejection the step does not grow;
//! - first step by Hairer's `hinit` (explicit Euler probe, `h⁸ max(‖f‖, ‖f′‖) = 0.01`);
//! - dense output of order 7 over each accepted step from 3 extra stages (14–16), computed
//!   only on request ([`Dop853::dense`]) so steps with no output or event cost 12
//!   evaluations (the 13th, `f(t+h, y₁)`, is the next step's first stage).
//!
//! The state is a fixed-size array `[f64; N]` (6 for orbits): no heap in a step.

// The coefficients keep Hairer's published 30 digits (rounded to f64 by the compiler).
#![allow(clippy::excessive_precision)]

/// Tolerances and limits of the integrator.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dop853Options {
    /// Relative tolerance (per component, scale `atol + rtol · max(|y₀|, |y₁|)`), > 0.
    pub rtol: f64,
    /// Absolute tolerance in the state's units, > 0.
    pub atol: f64,
    /// Largest step (s), > 0 (`f64::INFINITY` for no limit).
    pub h_max: f64,
    /// First step (s); 0 lets Hairer's `hinit` choose it.
    pub h_initial: f64,
    /// Most steps (accepted + rejected) before [`IntegrationError::TooManySteps`].
    pub max_steps: u64,
}

impl Default for Dop853Options {
    /// `rtol = 1e-11`, `atol = 1e-6`, no step limit, automatic first step, 10⁷ steps.
    fn default() -> Self {
        Self {
            rtol: 1e-11,
            atol: 1e-6,
            h_max: f64::INFINITY,
            h_initial: 0.0,
            max_steps: 10_000_000,
        }
    }
}

/// Why an integration stopped.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum IntegrationError<E> {
    /// The right-hand side refused a state (e.g. below the surface).
    #[error("{0}")]
    Model(E),
    /// An option outside its domain.
    #[error("integrator option `{name}` = {value} is invalid (allowed: {allowed})")]
    BadOption {
        /// Option name.
        name: &'static str,
        /// Value given.
        value: f64,
        /// Allowed range.
        allowed: &'static str,
    },
    /// The step fell below the round-off of `t` (a singularity or a far too tight tolerance).
    #[error("step size too small at t = {t_s} s (h = {h_s} s)")]
    StepTooSmall {
        /// Time reached (s).
        t_s: f64,
        /// Step tried (s).
        h_s: f64,
    },
    /// More than [`Dop853Options::max_steps`] steps.
    #[error("more than {max_steps} integrator steps (t = {t_s} s)")]
    TooManySteps {
        /// The limit.
        max_steps: u64,
        /// Time reached (s).
        t_s: f64,
    },
}

/// Counters of one integration.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Dop853Stats {
    /// Right-hand side evaluations.
    pub evaluations: u64,
    /// Accepted steps.
    pub accepted: u64,
    /// Rejected steps.
    pub rejected: u64,
}

/// The 7th-order interpolant over one accepted step `[t_old, t_old + h]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DenseStep<const N: usize> {
    t_old: f64,
    h: f64,
    rcont: [[f64; N]; 8],
}

impl<const N: usize> DenseStep<N> {
    /// Start of the step (s).
    pub fn t_start(&self) -> f64 {
        self.t_old
    }

    /// End of the step (s).
    pub fn t_end(&self) -> f64 {
        self.t_old + self.h
    }

    /// The state at `t` (Hairer's `contd8`; meant for `t` inside the step, extrapolates
    /// outside it).
    pub fn eval(&self, t: f64) -> [f64; N] {
        let s = (t - self.t_old) / self.h;
        let s1 = 1.0 - s;
        let r = &self.rcont;
        core::array::from_fn(|i| {
            r[0][i]
                + s * (r[1][i]
                    + s1 * (r[2][i]
                        + s * (r[3][i]
                            + s1 * (r[4][i] + s * (r[5][i] + s1 * (r[6][i] + s * r[7][i]))))))
        })
    }
}

// --- Coefficients (Hairer's dop853, method 1) ---
const C2: f64 = 0.526001519587677318785587544488e-01;
const C3: f64 = 0.789002279381515978178381316732e-01;
const C4: f64 = 0.118350341907227396726757197510e+00;
const C5: f64 = 0.281649658092772603273242802490e+00;
const C6: f64 = 0.333333333333333333333333333333e+00;
const C7: f64 = 0.25e+00;
const C8: f64 = 0.307692307692307692307692307692e+00;
const C9: f64 = 0.651282051282051282051282051282e+00;
const C10: f64 = 0.6e+00;
const C11: f64 = 0.857142857142857142857142857142e+00;
const C14: f64 = 0.1e+00;
const C15: f64 = 0.2e+00;
const C16: f64 = 0.777777777777777777777777777778e+00;

const B1: f64 = 5.42937341165687622380535766363e-2;
const B6: f64 = 4.45031289275240888144113950566e0;
const B7: f64 = 1.89151789931450038304281599044e0;
const B8: f64 = -5.8012039600105847814672114227e0;
const B9: f64 = 3.1116436695781989440891606237e-1;
const B10: f64 = -1.52160949662516078556178806805e-1;
const B11: f64 = 2.01365400804030348374776537501e-1;
const B12: f64 = 4.47106157277725905176885569043e-2;

const BHH1: f64 = 0.244094488188976377952755905512e+00;
const BHH2: f64 = 0.733846688281611857341361741547e+00;
const BHH3: f64 = 0.220588235294117647058823529412e-01;

const ER1: f64 = 0.1312004499419488073250102996e-01;
const ER6: f64 = -0.1225156446376204440720569753e+01;
const ER7: f64 = -0.4957589496572501915214079952e+00;
const ER8: f64 = 0.1664377182454986536961530415e+01;
const ER9: f64 = -0.3503288487499736816886487290e+00;
const ER10: f64 = 0.3341791187130174790297318841e+00;
const ER11: f64 = 0.8192320648511571246570742613e-01;
const ER12: f64 = -0.2235530786388629525884427845e-01;

const A21: f64 = 5.26001519587677318785587544488e-2;
const A31: f64 = 1.97250569845378994544595329183e-2;
const A32: f64 = 5.91751709536136983633785987549e-2;
const A41: f64 = 2.95875854768068491816892993775e-2;
const A43: f64 = 8.87627564304205475450678981324e-2;
const A51: f64 = 2.41365134159266685502369798665e-1;
const A53: f64 = -8.84549479328286085344864962717e-1;
const A54: f64 = 9.24834003261792003115737966543e-1;
const A61: f64 = 3.7037037037037037037037037037e-2;
const A64: f64 = 1.70828608729473871279604482173e-1;
const A65: f64 = 1.25467687566822425016691814123e-1;
const A71: f64 = 3.7109375e-2;
const A74: f64 = 1.70252211019544039314978060272e-1;
const A75: f64 = 6.02165389804559606850219397283e-2;
const A76: f64 = -1.7578125e-2;
const A81: f64 = 3.70920001185047927108779319836e-2;
const A84: f64 = 1.70383925712239993810214054705e-1;
const A85: f64 = 1.07262030446373284651809199168e-1;
const A86: f64 = -1.53194377486244017527936158236e-2;
const A87: f64 = 8.27378916381402288758473766002e-3;
const A91: f64 = 6.24110958716075717114429577812e-1;
const A94: f64 = -3.36089262944694129406857109825e0;
const A95: f64 = -8.68219346841726006818189891453e-1;
const A96: f64 = 2.75920996994467083049415600797e1;
const A97: f64 = 2.01540675504778934086186788979e1;
const A98: f64 = -4.34898841810699588477366255144e1;
const A101: f64 = 4.77662536438264365890433908527e-1;
const A104: f64 = -2.48811461997166764192642586468e0;
const A105: f64 = -5.90290826836842996371446475743e-1;
const A106: f64 = 2.12300514481811942347288949897e1;
const A107: f64 = 1.52792336328824235832596922938e1;
const A108: f64 = -3.32882109689848629194453265587e1;
const A109: f64 = -2.03312017085086261358222928593e-2;
const A111: f64 = -9.3714243008598732571704021658e-1;
const A114: f64 = 5.18637242884406370830023853209e0;
const A115: f64 = 1.09143734899672957818500254654e0;
const A116: f64 = -8.14978701074692612513997267357e0;
const A117: f64 = -1.85200656599969598641566180701e1;
const A118: f64 = 2.27394870993505042818970056734e1;
const A119: f64 = 2.49360555267965238987089396762e0;
const A1110: f64 = -3.0467644718982195003823669022e0;
const A121: f64 = 2.27331014751653820792359768449e0;
const A124: f64 = -1.05344954667372501984066689879e1;
const A125: f64 = -2.00087205822486249909675718444e0;
const A126: f64 = -1.79589318631187989172765950534e1;
const A127: f64 = 2.79488845294199600508499808837e1;
const A128: f64 = -2.85899827713502369474065508674e0;
const A129: f64 = -8.87285693353062954433549289258e0;
const A1210: f64 = 1.23605671757943030647266201528e1;
const A1211: f64 = 6.43392746015763530355970484046e-1;
const A141: f64 = 5.61675022830479523392909219681e-2;
const A147: f64 = 2.53500210216624811088794765333e-1;
const A148: f64 = -2.46239037470802489917441475441e-1;
const A149: f64 = -1.24191423263816360469010140626e-1;
const A1410: f64 = 1.5329179827876569731206322685e-1;
const A1411: f64 = 8.20105229563468988491666602057e-3;
const A1412: f64 = 7.56789766054569976138603589584e-3;
const A1413: f64 = -8.298e-3;
const A151: f64 = 3.18346481635021405060768473261e-2;
const A156: f64 = 2.83009096723667755288322961402e-2;
const A157: f64 = 5.35419883074385676223797384372e-2;
const A158: f64 = -5.49237485713909884646569340306e-2;
const A1511: f64 = -1.08347328697249322858509316994e-4;
const A1512: f64 = 3.82571090835658412954920192323e-4;
const A1513: f64 = -3.40465008687404560802977114492e-4;
const A1514: f64 = 1.41312443674632500278074618366e-1;
const A161: f64 = -4.28896301583791923408573538692e-1;
const A166: f64 = -4.69762141536116384314449447206e0;
const A167: f64 = 7.68342119606259904184240953878e0;
const A168: f64 = 4.06898981839711007970213554331e0;
const A169: f64 = 3.56727187455281109270669543021e-1;
const A1613: f64 = -1.39902416515901462129418009734e-3;
const A1614: f64 = 2.9475147891527723389556272149e0;
const A1615: f64 = -9.15095847217987001081870187138e0;

/// Dense-output weights `d[row][stage]`, rows `d4x … d7x` of Hairer's code, columns the
/// stages 1, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16.
const D: [[f64; 12]; 4] = [
    [
        -0.84289382761090128651353491142e+01,
        0.56671495351937776962531783590e+00,
        -0.30689499459498916912797304727e+01,
        0.23846676565120698287728149680e+01,
        0.21170345824450282767155149946e+01,
        -0.87139158377797299206789907490e+00,
        0.22404374302607882758541771650e+01,
        0.63157877876946881815570249290e+00,
        -0.88990336451333310820698117400e-01,
        0.18148505520854727256656404962e+02,
        -0.91946323924783554000451984436e+01,
        -0.44360363875948939664310572000e+01,
    ],
    [
        0.10427508642579134603413151009e+02,
        0.24228349177525818288430175319e+03,
        0.16520045171727028198505394887e+03,
        -0.37454675472269020279518312152e+03,
        -0.22113666853125306036270938578e+02,
        0.77334326684722638389603898808e+01,
        -0.30674084731089398182061213626e+02,
        -0.93321305264302278729567221706e+01,
        0.15697238121770843886131091075e+02,
        -0.31139403219565177677282850411e+02,
        -0.93529243588444783865713862664e+01,
        0.35816841486394083752465898540e+02,
    ],
    [
        0.19985053242002433820987653617e+02,
        -0.38703730874935176555105901742e+03,
        -0.18917813819516756882830838328e+03,
        0.52780815920542364900561016686e+03,
        -0.11573902539959630126141871134e+02,
        0.68812326946963000169666922661e+01,
        -0.10006050966910838403183860980e+01,
        0.77771377980534432092869265740e+00,
        -0.27782057523535084065932004339e+01,
        -0.60196695231264120758267380846e+02,
        0.84320405506677161018159903784e+02,
        0.11992291136182789328035130030e+02,
    ],
    [
        -0.25693933462703749003312586129e+02,
        -0.15418974869023643374053993627e+03,
        -0.23152937917604549567536039109e+03,
        0.35763911791061412378285349910e+03,
        0.93405324183624310003907691704e+02,
        -0.37458323136451633156875139351e+02,
        0.10409964950896230045147246184e+03,
        0.29840293426660503123344363579e+02,
        -0.43533456590011143754432175058e+02,
        0.96324553959188282948394950600e+02,
        -0.39177261675615439165231486172e+02,
        -0.14972683625798562581422125276e+03,
    ],
];

const SAFETY: f64 = 0.9;
const FAC_MIN: f64 = 0.333;
const FAC_MAX: f64 = 6.0;
const UROUND: f64 = 2.3e-16;

/// `y + h Σ a_j k_j` over the given (coefficient, stage) pairs.
#[inline(always)]
fn combo<const N: usize, const M: usize>(
    y: &[f64; N],
    h: f64,
    terms: [(f64, &[f64; N]); M],
) -> [f64; N] {
    core::array::from_fn(|i| {
        let mut s = 0.0;
        for (a, k) in &terms {
            s += a * k[i];
        }
        y[i] + h * s
    })
}

/// The integrator between steps: time, state, `f(t, y)`, next step size, and the stages of
/// the last accepted step (for [`Dop853::dense`]).
///
/// Forward integration only (`t_end > t`).
#[derive(Clone, Debug)]
pub struct Dop853<const N: usize> {
    opts: Dop853Options,
    t: f64,
    y: [f64; N],
    /// `f(t, y)` at the current state (the next step's first stage).
    f_now: [f64; N],
    /// Stages 1–16 of the last step tried (14–16 only after [`Dop853::dense`]).
    k: [[f64; N]; 16],
    /// State and time at the start of the last accepted step, and its size.
    y_old: [f64; N],
    t_old: f64,
    h_last: f64,
    h: f64,
    reject: bool,
    stats: Dop853Stats,
}

impl<const N: usize> Dop853<N> {
    /// Starts at `(t0, y0)`; `f(t, y)` is the right-hand side. `t_end` (> `t0`) bounds the
    /// automatic first step.
    pub fn new<E, F>(
        f: &mut F,
        t0: f64,
        y0: [f64; N],
        t_end: f64,
        opts: Dop853Options,
    ) -> Result<Self, IntegrationError<E>>
    where
        F: FnMut(f64, &[f64; N]) -> Result<[f64; N], E>,
    {
        let bad = |name, value, allowed| {
            Err(IntegrationError::BadOption {
                name,
                value,
                allowed,
            })
        };
        if !(opts.rtol > 0.0 && opts.rtol.is_finite()) {
            return bad("rtol", opts.rtol, "finite, > 0");
        }
        if !(opts.atol > 0.0 && opts.atol.is_finite()) {
            return bad("atol", opts.atol, "finite, > 0");
        }
        if opts.h_max.is_nan() || opts.h_max <= 0.0 {
            return bad("h_max", opts.h_max, "> 0");
        }
        if !(opts.h_initial >= 0.0 && opts.h_initial.is_finite()) {
            return bad("h_initial", opts.h_initial, "finite, ≥ 0 (0 = automatic)");
        }
        if t_end.partial_cmp(&t0) != Some(core::cmp::Ordering::Greater) {
            return bad("t_end", t_end, "> t0 (forward integration)");
        }
        let f_now = f(t0, &y0).map_err(IntegrationError::Model)?;
        let mut stats = Dop853Stats {
            evaluations: 1,
            ..Dop853Stats::default()
        };
        let h_max = opts.h_max.min(t_end - t0);
        let h = if opts.h_initial > 0.0 {
            opts.h_initial.min(h_max)
        } else {
            stats.evaluations += 1;
            hinit(f, t0, &y0, &f_now, h_max, &opts)?
        };
        Ok(Self {
            opts,
            t: t0,
            y: y0,
            f_now,
            k: [[0.0; N]; 16],
            y_old: y0,
            t_old: t0,
            h_last: 0.0,
            h,
            reject: false,
            stats,
        })
    }

    /// Current time (s).
    pub fn t(&self) -> f64 {
        self.t
    }

    /// Current state.
    pub fn y(&self) -> &[f64; N] {
        &self.y
    }

    /// `f(t, y)` at the current state.
    pub fn dy(&self) -> &[f64; N] {
        &self.f_now
    }

    /// State at the start of the last accepted step.
    pub fn y_old(&self) -> &[f64; N] {
        &self.y_old
    }

    /// Start time of the last accepted step.
    pub fn t_old(&self) -> f64 {
        self.t_old
    }

    /// `f` at the start of the last accepted step.
    pub fn dy_old(&self) -> &[f64; N] {
        &self.k[0]
    }

    /// Step the controller will try next (s).
    pub fn next_step(&self) -> f64 {
        self.h
    }

    /// Counters so far.
    pub fn stats(&self) -> Dop853Stats {
        self.stats
    }

    /// Takes one accepted step towards `t_end` (never past it; the last step lands on it
    /// exactly), rejecting and retrying as the error control demands.
    pub fn step<E, F>(&mut self, f: &mut F, t_end: f64) -> Result<(), IntegrationError<E>>
    where
        F: FnMut(f64, &[f64; N]) -> Result<[f64; N], E>,
    {
        let n = N as f64;
        let model = IntegrationError::Model;
        loop {
            if self.stats.accepted + self.stats.rejected >= self.opts.max_steps {
                return Err(IntegrationError::TooManySteps {
                    max_steps: self.opts.max_steps,
                    t_s: self.t,
                });
            }
            let mut h = self.h.min(self.opts.h_max);
            if 0.1 * h.abs() <= self.t.abs() * UROUND || h.is_nan() || h <= 0.0 {
                return Err(IntegrationError::StepTooSmall {
                    t_s: self.t,
                    h_s: h,
                });
            }
            let last = self.t + 1.01 * h >= t_end;
            if last {
                h = t_end - self.t;
            }
            let (t, y) = (self.t, self.y);
            let k = &mut self.k;
            k[0] = self.f_now;
            let k1 = k[0];
            k[1] = f(t + C2 * h, &combo(&y, h, [(A21, &k1)])).map_err(model)?;
            k[2] = f(t + C3 * h, &combo(&y, h, [(A31, &k1), (A32, &k[1])])).map_err(model)?;
            k[3] = f(t + C4 * h, &combo(&y, h, [(A41, &k1), (A43, &k[2])])).map_err(model)?;
            k[4] = f(
                t + C5 * h,
                &combo(&y, h, [(A51, &k1), (A53, &k[2]), (A54, &k[3])]),
            )
            .map_err(model)?;
            k[5] = f(
                t + C6 * h,
                &combo(&y, h, [(A61, &k1), (A64, &k[3]), (A65, &k[4])]),
            )
            .map_err(model)?;
            k[6] = f(
                t + C7 * h,
                &combo(
                    &y,
                    h,
                    [(A71, &k1), (A74, &k[3]), (A75, &k[4]), (A76, &k[5])],
                ),
            )
            .map_err(model)?;
            k[7] = f(
                t + C8 * h,
                &combo(
                    &y,
                    h,
                    [
                        (A81, &k1),
                        (A84, &k[3]),
                        (A85, &k[4]),
                        (A86, &k[5]),
                        (A87, &k[6]),
                    ],
                ),
            )
            .map_err(model)?;
            k[8] = f(
                t + C9 * h,
                &combo(
                    &y,
                    h,
                    [
                        (A91, &k1),
                        (A94, &k[3]),
                        (A95, &k[4]),
                        (A96, &k[5]),
                        (A97, &k[6]),
                        (A98, &k[7]),
                    ],
                ),
            )
            .map_err(model)?;
            k[9] = f(
                t + C10 * h,
                &combo(
                    &y,
                    h,
                    [
                        (A101, &k1),
                        (A104, &k[3]),
                        (A105, &k[4]),
                        (A106, &k[5]),
                        (A107, &k[6]),
                        (A108, &k[7]),
                        (A109, &k[8]),
                    ],
                ),
            )
            .map_err(model)?;
            k[10] = f(
                t + C11 * h,
                &combo(
                    &y,
                    h,
                    [
                        (A111, &k1),
                        (A114, &k[3]),
                        (A115, &k[4]),
                        (A116, &k[5]),
                        (A117, &k[6]),
                        (A118, &k[7]),
                        (A119, &k[8]),
                        (A1110, &k[9]),
                    ],
                ),
            )
            .map_err(model)?;
            let t_new = if last { t_end } else { t + h };
            k[11] = f(
                t_new,
                &combo(
                    &y,
                    h,
                    [
                        (A121, &k1),
                        (A124, &k[3]),
                        (A125, &k[4]),
                        (A126, &k[5]),
                        (A127, &k[6]),
                        (A128, &k[7]),
                        (A129, &k[8]),
                        (A1210, &k[9]),
                        (A1211, &k[10]),
                    ],
                ),
            )
            .map_err(model)?;
            self.stats.evaluations += 11;
            let bsum: [f64; N] = core::array::from_fn(|i| {
                B1 * k1[i]
                    + B6 * k[5][i]
                    + B7 * k[6][i]
                    + B8 * k[7][i]
                    + B9 * k[8][i]
                    + B10 * k[9][i]
                    + B11 * k[10][i]
                    + B12 * k[11][i]
            });
            let y_new: [f64; N] = core::array::from_fn(|i| y[i] + h * bsum[i]);
            // Error estimate (Hairer's err, err2).
            let (mut err, mut err2) = (0.0, 0.0);
            for i in 0..N {
                let sk = self.opts.atol + self.opts.rtol * y[i].abs().max(y_new[i].abs());
                let e3 = bsum[i] - BHH1 * k1[i] - BHH2 * k[8][i] - BHH3 * k[11][i];
                err2 += (e3 / sk) * (e3 / sk);
                let e5 = ER1 * k1[i]
                    + ER6 * k[5][i]
                    + ER7 * k[6][i]
                    + ER8 * k[7][i]
                    + ER9 * k[8][i]
                    + ER10 * k[9][i]
                    + ER11 * k[10][i]
                    + ER12 * k[11][i];
                err += (e5 / sk) * (e5 / sk);
            }
            let mut deno = err + 0.01 * err2;
            if deno <= 0.0 {
                deno = 1.0;
            }
            let err = h.abs() * err * (1.0 / (deno * n)).sqrt();
            let fac11 = err.powf(1.0 / 8.0);
            if err <= 1.0 {
                let fac = (1.0 / FAC_MAX).max((1.0 / FAC_MIN).min(fac11 / SAFETY));
                let mut h_new = h / fac;
                k[12] = f(t_new, &y_new).map_err(model)?;
                self.stats.evaluations += 1;
                self.stats.accepted += 1;
                if self.reject {
                    h_new = h_new.min(h);
                }
                self.reject = false;
                self.y_old = y;
                self.t_old = t;
                self.h_last = h;
                self.y = y_new;
                self.t = t_new;
                self.f_now = k[12];
                self.h = h_new.min(self.opts.h_max);
                return Ok(());
            }
            // Rejected: shrink (at most by 1/f_min) and retry.
            self.h = h / (1.0 / FAC_MIN).min(fac11 / SAFETY);
            self.reject = true;
            self.stats.rejected += 1;
        }
    }

    /// Restarts from `(t, y)` (a rollback to an earlier state or a jump), keeping the
    /// step-size guess: `f(t, y)` is re-evaluated.
    pub fn reset_to<E, F>(
        &mut self,
        f: &mut F,
        t: f64,
        y: [f64; N],
    ) -> Result<(), IntegrationError<E>>
    where
        F: FnMut(f64, &[f64; N]) -> Result<[f64; N], E>,
    {
        self.f_now = f(t, &y).map_err(IntegrationError::Model)?;
        self.stats.evaluations += 1;
        self.t = t;
        self.y = y;
        self.reject = false;
        Ok(())
    }

    /// The 7th-order interpolant over the last accepted step (3 more evaluations, stages
    /// 14–16 of Hairer's dense output). Call it at most once per step.
    pub fn dense<E, F>(&mut self, f: &mut F) -> Result<DenseStep<N>, IntegrationError<E>>
    where
        F: FnMut(f64, &[f64; N]) -> Result<[f64; N], E>,
    {
        let model = IntegrationError::Model;
        let (t, h, y) = (self.t_old, self.h_last, self.y_old);
        let k = &mut self.k;
        k[13] = f(
            t + C14 * h,
            &combo(
                &y,
                h,
                [
                    (A141, &k[0]),
                    (A147, &k[6]),
                    (A148, &k[7]),
                    (A149, &k[8]),
                    (A1410, &k[9]),
                    (A1411, &k[10]),
                    (A1412, &k[11]),
                    (A1413, &k[12]),
                ],
            ),
        )
        .map_err(model)?;
        k[14] = f(
            t + C15 * h,
            &combo(
                &y,
                h,
                [
                    (A151, &k[0]),
                    (A156, &k[5]),
                    (A157, &k[6]),
                    (A158, &k[7]),
                    (A1511, &k[10]),
                    (A1512, &k[11]),
                    (A1513, &k[12]),
                    (A1514, &k[13]),
                ],
            ),
        )
        .map_err(model)?;
        k[15] = f(
            t + C16 * h,
            &combo(
                &y,
                h,
                [
                    (A161, &k[0]),
                    (A166, &k[5]),
                    (A167, &k[6]),
                    (A168, &k[7]),
                    (A169, &k[8]),
                    (A1613, &k[12]),
                    (A1614, &k[13]),
                    (A1615, &k[14]),
                ],
            ),
        )
        .map_err(model)?;
        self.stats.evaluations += 3;
        const STAGES: [usize; 12] = [0, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15];
        let mut rcont = [[0.0; N]; 8];
        for i in 0..N {
            let ydiff = self.y[i] - y[i];
            let bspl = h * k[0][i] - ydiff;
            rcont[0][i] = y[i];
            rcont[1][i] = ydiff;
            rcont[2][i] = bspl;
            rcont[3][i] = ydiff - h * k[12][i] - bspl;
            for (row, d) in D.iter().enumerate() {
                let mut s = 0.0;
                for (dj, &j) in d.iter().zip(STAGES.iter()) {
                    s += dj * k[j][i];
                }
                rcont[4 + row][i] = h * s;
            }
        }
        Ok(DenseStep { t_old: t, h, rcont })
    }
}

/// Hairer's `hinit`: a first step with `h⁸ · max(‖f₀‖, ‖f′‖) = 0.01` (weighted RMS norms).
fn hinit<const N: usize, E, F>(
    f: &mut F,
    t0: f64,
    y0: &[f64; N],
    f0: &[f64; N],
    h_max: f64,
    opts: &Dop853Options,
) -> Result<f64, IntegrationError<E>>
where
    F: FnMut(f64, &[f64; N]) -> Result<[f64; N], E>,
{
    let (mut dnf, mut dny) = (0.0, 0.0);
    for i in 0..N {
        let sk = opts.atol + opts.rtol * y0[i].abs();
        dnf += (f0[i] / sk).powi(2);
        dny += (y0[i] / sk).powi(2);
    }
    let mut h = if dnf <= 1e-10 || dny <= 1e-10 {
        1e-6
    } else {
        (dny / dnf).sqrt() * 0.01
    };
    h = h.min(h_max);
    let y1: [f64; N] = core::array::from_fn(|i| y0[i] + h * f0[i]);
    let f1 = f(t0 + h, &y1).map_err(IntegrationError::Model)?;
    let mut der2 = 0.0;
    for i in 0..N {
        let sk = opts.atol + opts.rtol * y0[i].abs();
        der2 += ((f1[i] - f0[i]) / sk).powi(2);
    }
    let der2 = der2.sqrt() / h;
    let der12 = der2.abs().max(dnf.sqrt());
    let h1 = if der12 <= 1e-15 {
        (h * 1e-3).max(1e-6)
    } else {
        (0.01 / der12).powf(1.0 / 8.0)
    };
    Ok((100.0 * h).min(h1).min(h_max))
}

#[cfg(test)]
mod tests {
    use super::*;
    use core::convert::Infallible;

    /// Harmonic oscillator `x'' = −x`: exact `(cos t, −sin t)` from `(1, 0)`.
    fn osc(_t: f64, y: &[f64; 2]) -> Result<[f64; 2], Infallible> {
        Ok([y[1], -y[0]])
    }

    fn fixed(h: f64) -> Dop853Options {
        Dop853Options {
            rtol: 1e6,
            atol: 1e6,
            h_max: h,
            h_initial: h,
            max_steps: 1_000_000,
        }
    }

    /// Global error at t = 2 with fixed steps h and h/2: ratio ≈ 2⁸ (order 8).
    #[test]
    fn global_order_is_eight_on_a_linear_ode() {
        let err = |h: f64| {
            let mut f = osc;
            let mut ig = Dop853::new(&mut f, 0.0, [1.0, 0.0], 2.0, fixed(h)).unwrap();
            while ig.t() < 2.0 {
                ig.step(&mut f, 2.0).unwrap();
            }
            ((ig.y()[0] - 2f64.cos()).powi(2) + (ig.y()[1] + 2f64.sin()).powi(2)).sqrt()
        };
        let (e1, e2) = (err(0.5), err(0.25));
        let order = (e1 / e2).log2();
        assert!(
            (7.6..8.6).contains(&order),
            "order {order} ({e1:e}, {e2:e})"
        );
    }

    /// Dense output error at mid-step ∝ h⁸ (local error of a 7th-order interpolant).
    #[test]
    fn dense_output_is_seventh_order() {
        let err = |h: f64| {
            let mut f = osc;
            let mut ig = Dop853::new(&mut f, 0.0, [1.0, 0.0], 10.0, fixed(h)).unwrap();
            ig.step(&mut f, 10.0).unwrap();
            let d = ig.dense(&mut f).unwrap();
            let tm = 0.37 * h;
            let y = d.eval(tm);
            assert_eq!(d.eval(h), *ig.y());
            (y[0] - tm.cos()).abs().max((y[1] + tm.sin()).abs())
        };
        let (e1, e2) = (err(0.8), err(0.4));
        let order = (e1 / e2).log2();
        assert!(order > 7.3, "local order {order} ({e1:e}, {e2:e})");
    }

    #[test]
    fn adaptive_run_meets_the_tolerance_and_lands_on_t_end() {
        let mut f = osc;
        let opts = Dop853Options {
            rtol: 1e-10,
            atol: 1e-12,
            ..Dop853Options::default()
        };
        let t_end = 20.0 * core::f64::consts::PI + 0.3;
        let mut ig = Dop853::new(&mut f, 0.0, [1.0, 0.0], t_end, opts).unwrap();
        while ig.t() < t_end {
            ig.step(&mut f, t_end).unwrap();
        }
        assert_eq!(ig.t(), t_end);
        let e = (ig.y()[0] - t_end.cos())
            .abs()
            .max((ig.y()[1] + t_end.sin()).abs());
        assert!(e < 1e-8, "{e:e}");
        assert!(ig.stats().accepted > 10);
    }

    #[test]
    fn bad_options_are_named() {
        let mut f = osc;
        let o = Dop853Options {
            rtol: -1.0,
            ..Dop853Options::default()
        };
        let e = Dop853::new(&mut f, 0.0, [1.0, 0.0], 1.0, o).unwrap_err();
        assert!(e.to_string().contains("rtol"), "{e}");
        let e = Dop853::new(&mut f, 1.0, [1.0, 0.0], 0.0, Dop853Options::default()).unwrap_err();
        assert!(e.to_string().contains("t_end"), "{e}");
    }

    #[test]
    fn model_errors_stop_the_integration() {
        let mut f = |t: f64, y: &[f64; 1]| if t > 0.5 { Err("boom") } else { Ok([y[0]]) };
        let mut ig = Dop853::new(&mut f, 0.0, [1.0], 1.0, Dop853Options::default()).unwrap();
        let mut res = Ok(());
        while res.is_ok() && ig.t() < 1.0 {
            res = ig.step(&mut f, 1.0);
        }
        assert_eq!(res, Err(IntegrationError::Model("boom")));
    }
}
