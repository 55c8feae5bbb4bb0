//! Health flags of a minor frame.

/// Bit set of what went wrong (0 = nominal).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct FswStatus(pub u16);

impl FswStatus {
    /// Attitude or rate measurement non-finite or quaternion norm off by more than 1 %.
    pub const ATTITUDE_INVALID: u16 = 1 << 0;
    /// Position/velocity undefined (orbital frame cannot be built).
    pub const NAVIGATION_INVALID: u16 = 1 << 1;
    /// The law refused its inputs (non-finite momentum or guidance).
    pub const LAW_INVALID: u16 = 1 << 2;
    /// The actuator could not realise the demand in full (saturated / scaled).
    pub const ACTUATOR_LIMITED: u16 = 1 << 3;
    /// The safe command was issued this control instant.
    pub const SAFE_COMMAND: u16 = 1 << 4;

    /// True when no flag is set.
    pub fn nominal(self) -> bool {
        self.0 == 0
    }

    /// True when `flag` is set.
    pub fn has(self, flag: u16) -> bool {
        self.0 & flag != 0
    }

    pub(crate) fn set(&mut self, flag: u16) {
        self.0 |= flag;
    }
}
