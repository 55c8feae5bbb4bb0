//! Finiteness checks shared by parameter validation and input screening.
use crate::{Mat3, Quat, Vec3};

pub(crate) fn vec3(v: &Vec3) -> bool {
    v.x.is_finite() && v.y.is_finite() && v.z.is_finite()
}

pub(crate) fn quat(q: &Quat) -> bool {
    q.w.is_finite() && q.i.is_finite() && q.j.is_finite() && q.k.is_finite()
}

pub(crate) fn mat3(m: &Mat3) -> bool {
    m.iter().all(|x| x.is_finite())
}
