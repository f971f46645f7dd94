//! SplitMix64 (Steele, Lea and Flood 2014): a small, fast generator whose stream is a
//! function of the seed alone, so the same seed chooses the same variants everywhere.

pub(crate) struct SplitMix64(u64);

impl SplitMix64 {
    pub(crate) fn new(seed: u64) -> SplitMix64 {
        SplitMix64(seed)
    }

    pub(crate) fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// A number in 0..n (n > 0), by multiplication (Lemire 2019) without the rejection
    /// step: the bias is below n / 2^64.
    pub(crate) fn below(&mut self, n: u64) -> u64 {
        ((u128::from(self.next_u64()) * u128::from(n)) >> 64) as u64
    }
}

/// The combinations 0..n in a random order, drawn one at a time (a lazy Fisher-Yates
/// shuffle), so a search that stops early costs only what it drew.
pub(crate) struct Shuffle {
    rest: Vec<u64>,
    drawn: usize,
    random: SplitMix64,
}

impl Shuffle {
    pub(crate) fn new(n: u64, seed: u64) -> Shuffle {
        Shuffle {
            rest: (0..n).collect(),
            drawn: 0,
            random: SplitMix64::new(seed),
        }
    }
}

impl Iterator for Shuffle {
    type Item = u64;

    fn next(&mut self) -> Option<u64> {
        let left = self.rest.len() - self.drawn;
        if left == 0 {
            return None;
        }
        let j = self.drawn + self.random.below(left as u64) as usize;
        self.rest.swap(self.drawn, j);
        self.drawn += 1;
        Some(self.rest[self.drawn - 1])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn splitmix64_matches_the_reference_stream() {
        // the reference implementation's first outputs for seed 1234567
        let mut r = SplitMix64::new(1234567);
        let first: Vec<u64> = (0..3).map(|_| r.next_u64()).collect();
        assert_eq!(
            first,
            [
                6457827717110365317,
                3203168211198807973,
                9817491932198370423
            ]
        );
    }

    #[test]
    fn a_shuffle_is_a_permutation() {
        let mut all: Vec<u64> = Shuffle::new(50, 7).collect();
        assert_ne!(all, (0..50).collect::<Vec<u64>>());
        all.sort_unstable();
        assert_eq!(all, (0..50).collect::<Vec<u64>>());
    }
}
