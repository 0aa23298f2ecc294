//! PCG32 (O'Neill 2014, "PCG: A Family of Simple Fast Space-Efficient
//! Statistically Good Algorithms for Random Number Generation"), the generator
//! Mitsuba's `independent` sampler uses. Deterministic for a (seed, stream).

/// A 64-bit state, 32-bit output permuted congruential generator.
#[derive(Clone, Debug)]
pub struct Pcg32 {
    state: u64,
    inc: u64,
}

const MULT: u64 = 0x5851_f42d_4c95_7f2d;

impl Pcg32 {
    /// Seeds the generator with an initial state and a stream selector.
    pub fn new(seed: u64, stream: u64) -> Self {
        let mut r = Self {
            state: 0,
            inc: (stream << 1) | 1,
        };
        r.next_u32();
        r.state = r.state.wrapping_add(seed);
        r.next_u32();
        r
    }

    /// The next uniformly distributed 32-bit integer.
    #[inline]
    pub fn next_u32(&mut self) -> u32 {
        let old = self.state;
        self.state = old.wrapping_mul(MULT).wrapping_add(self.inc);
        let xorshifted = (((old >> 18) ^ old) >> 27) as u32;
        let rot = (old >> 59) as u32;
        xorshifted.rotate_right(rot)
    }

    /// A uniform float in `[0, 1)` (23 random mantissa bits, never 1.0).
    #[inline]
    pub fn next_f32(&mut self) -> f32 {
        f32::from_bits((self.next_u32() >> 9) | 0x3f80_0000) - 1.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn deterministic_and_uniform() {
        let mut a = Pcg32::new(42, 7);
        let mut b = Pcg32::new(42, 7);
        let mut c = Pcg32::new(42, 8);
        let (mut sum, n) = (0.0f64, 100_000);
        let mut differs = false;
        for _ in 0..n {
            let x = a.next_f32();
            assert_eq!(x, b.next_f32());
            differs |= x != c.next_f32();
            assert!((0.0..1.0).contains(&x));
            sum += x as f64;
        }
        assert!(differs, "streams must differ");
        assert!((sum / n as f64 - 0.5).abs() < 0.005);
    }
}
