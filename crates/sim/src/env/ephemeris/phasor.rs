//! Unit phasors `cos x + i sin x`: sines and cosines of sums of angles by products,
//! the device behind the fast evaluation of the Sun and Moon series.

/// `cos + i sin` of an angle; products add the angles.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Cs {
    pub c: f64,
    pub s: f64,
}

impl Cs {
    pub const ONE: Cs = Cs { c: 1.0, s: 0.0 };

    pub fn of(x_rad: f64) -> Cs {
        let (s, c) = x_rad.sin_cos();
        Cs { c, s }
    }

    pub fn mul(self, o: Cs) -> Cs {
        Cs {
            c: self.c * o.c - self.s * o.s,
            s: self.s * o.c + self.c * o.s,
        }
    }

    pub fn conj(self) -> Cs {
        Cs {
            c: self.c,
            s: -self.s,
        }
    }
}
