//! The list of value references fmi2GetReal read last, as byte offsets. A master reads the same
//! outputs after every step; a list equal to the last one is read at its offsets, without looking
//! each reference up in the model's table again.

use super::info::NOT_INLINE;

/// Value references whose Reals all sit inline in the snapshot (`ModelInfo::inline_offsets`), and
/// their offsets.
#[derive(Debug, Default)]
pub struct ReadPlan {
    references: Vec<u32>,
    offsets: Vec<u32>,
}

impl ReadPlan {
    /// Room for lists of up to `capacity` references, allocated now: learning never allocates.
    pub fn with_capacity(capacity: usize) -> Self {
        ReadPlan { references: Vec::with_capacity(capacity), offsets: Vec::with_capacity(capacity) }
    }

    /// The offsets of `vrs`, if it is the list last learned.
    #[inline]
    pub fn offsets_of(&self, vrs: &[u32]) -> Option<&[u32]> {
        (!vrs.is_empty() && self.references == vrs).then_some(&self.offsets)
    }

    /// Remembers `vrs` if every one of them has an offset in `inline_offsets` (index = value
    /// reference) and the list fits the room; else no list is remembered.
    pub fn learn(&mut self, vrs: &[u32], inline_offsets: &[u32]) {
        self.references.clear();
        self.offsets.clear();
        let offset = |&vr: &u32| inline_offsets.get(vr as usize).copied().filter(|&o| o != NOT_INLINE);
        if vrs.len() <= self.references.capacity() && vrs.iter().all(|vr| offset(vr).is_some()) {
            self.references.extend_from_slice(vrs);
            self.offsets.extend(vrs.iter().filter_map(offset));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_list_is_planned_only_if_all_inline_and_only_for_itself() {
        let offsets = [8, NOT_INLINE, 16, 24];
        let mut plan = ReadPlan::with_capacity(4);
        plan.learn(&[0, 2, 3], &offsets);
        assert_eq!(plan.offsets_of(&[0, 2, 3]), Some(&[8, 16, 24][..]));
        assert_eq!(plan.offsets_of(&[0, 3, 2]), None);
        assert_eq!(plan.offsets_of(&[0, 2]), None);
        plan.learn(&[0, 1], &offsets);
        assert_eq!(plan.offsets_of(&[0, 1]), None);
        assert_eq!(plan.offsets_of(&[0, 2, 3]), None, "a list not planned forgets the last");
        plan.learn(&[0, 9], &offsets);
        assert_eq!(plan.offsets_of(&[0, 9]), None, "an unknown reference is not planned");
        plan.learn(&[0, 0, 2, 3, 3], &offsets);
        assert_eq!(plan.offsets_of(&[0, 0, 2, 3, 3]), None, "longer than the room: not planned");
        plan.learn(&[], &offsets);
        assert_eq!(plan.offsets_of(&[]), None);
    }
}
