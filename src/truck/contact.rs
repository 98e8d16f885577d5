//! Which axle groups' tyres are on the road: a contact set, one bit per axle group (bit i:
//! axle group i, in the order truck front, truck rear, trailer front, trailer rear). Each of
//! the 16 sets is a contact mode with its own equations (a tyre off the road carries no force).

/// A set of axle groups in contact with the road.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct ContactSet(u8);

impl ContactSet {
    /// Every tyre on the road.
    pub const ALL: ContactSet = ContactSet(0b1111);
    /// None on the road.
    pub const NONE: ContactSet = ContactSet(0);
    /// The number of contact sets (modes).
    pub const COUNT: usize = 16;

    /// The set of bit pattern `bits` (bit i: axle group i); None beyond four axle groups.
    pub const fn from_bits(bits: u8) -> Option<ContactSet> {
        if bits <= 0b1111 {
            Some(ContactSet(bits))
        } else {
            None
        }
    }

    /// The bit pattern (as stored in an FMU state).
    pub const fn bits(self) -> u8 {
        self.0
    }

    /// 0..16, for tables kept per contact mode.
    pub const fn index(self) -> usize {
        self.0 as usize
    }

    /// Axle group i alone.
    pub const fn only(i: usize) -> ContactSet {
        ContactSet(1 << i)
    }

    pub const fn contains(self, i: usize) -> bool {
        self.0 & (1 << i) != 0
    }

    pub const fn is_empty(self) -> bool {
        self.0 == 0
    }

    /// Those of `self` and `other` that are in one of them only: the set after the tyres in
    /// `other` changed contact.
    pub const fn toggled(self, other: ContactSet) -> ContactSet {
        ContactSet(self.0 ^ other.0)
    }

    pub const fn union(self, other: ContactSet) -> ContactSet {
        ContactSet(self.0 | other.0)
    }

    /// Per axle group: on the road.
    pub fn on_road(self) -> [bool; 4] {
        std::array::from_fn(|i| self.contains(i))
    }

    /// Per axle group: off the road.
    pub fn flying(self) -> [bool; 4] {
        std::array::from_fn(|i| !self.contains(i))
    }

    /// Every contact set, in bit order.
    pub fn all_sets() -> impl Iterator<Item = ContactSet> {
        (0..Self::COUNT as u8).map(ContactSet)
    }
}

#[cfg(test)]
mod tests {
    use super::ContactSet;

    #[test]
    fn sets_and_their_bits() {
        let s = ContactSet::from_bits(0b1011).unwrap();
        assert_eq!(s.on_road(), [true, true, false, true]);
        assert_eq!(s.flying(), [false, false, true, false]);
        assert_eq!(s.toggled(ContactSet::only(2)), ContactSet::ALL);
        assert_eq!(ContactSet::ALL.toggled(ContactSet::ALL), ContactSet::NONE);
        assert!(ContactSet::from_bits(16).is_none() && ContactSet::all_sets().count() == 16);
        assert_eq!(
            ContactSet::only(0).union(ContactSet::only(3)).bits(),
            0b1001
        );
    }
}
