//! A fast 64-bit hash of 64-bit words, for the tables that merge repeated vertices
//! (`check::weld`, `render::vertex::weld`): each word folded in by a multiply and a rotate,
//! then MurmurHash3's finalizer. Not for anything an attacker chooses.

/// `h` with the word `x` folded in.
#[inline(always)]
pub fn mix(h: u64, x: u64) -> u64 {
    const K: u64 = 0x9e37_79b9_7f4a_7c15;
    (h ^ x).wrapping_mul(K).rotate_left(23)
}

/// MurmurHash3's finalizer: every input bit reaches every output bit, the high half
/// (where hash tables start their probes) included.
#[inline(always)]
pub fn finish(mut h: u64) -> u64 {
    h ^= h >> 33;
    h = h.wrapping_mul(0xff51_afd7_ed55_8ccd);
    h ^= h >> 33;
    h = h.wrapping_mul(0xc4ce_b9fe_1a85_ec53);
    h ^ (h >> 33)
}

#[cfg(test)]
mod tests {
    #[test]
    fn a_word_changes_the_hash_and_the_finalizer_spreads_one_bit() {
        let h = |words: &[u64]| super::finish(words.iter().fold(0, |h, &x| super::mix(h, x)));
        assert_ne!(h(&[1, 2]), h(&[2, 1]));
        assert_ne!(h(&[0]), h(&[1]));
        // One input bit flips about half of the output's.
        let flipped = (super::finish(1) ^ super::finish(0)).count_ones();
        assert!((16..=48).contains(&flipped), "{flipped} bits");
    }
}
