//! Seeds: every random number of a run comes from a seed derived here, so the same experiment
//! seed gives bit-identical results on the same build, whatever the number of threads.

use rand_core::Rng;
use rand_pcg::Pcg64;

/// A uniform number in [0, 1) from the top 53 bits.
pub fn unit(rng: &mut Pcg64) -> f64 {
    (rng.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
}

/// The SplitMix64 finaliser: decorrelates nearby seeds.
pub fn mix(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// The seed of replicate `i` of an experiment seeded `seed`.
pub fn replicate_seed(seed: u64, i: usize) -> u64 {
    mix(seed ^ mix(i as u64))
}

/// The experiment seed of cell `cell` of a sweep seeded `seed`: its replicate `i` runs with
/// [`replicate_seed`]`(cell_seed(seed, cell), i)`. It depends on the cell's index in the
/// whole sweep only, so running a sweep in shards cannot change any cell's results.
pub fn cell_seed(seed: u64, cell: usize) -> u64 {
    mix(seed ^ mix((cell as u64) ^ 0x5EE9_CE11_5EE9_CE11))
}

/// The seed of the CDM flock's start in replicate `seed` (a separate stream from the start
/// pose).
pub fn flock_seed(seed: u64) -> u64 {
    mix(seed ^ 0xC0D5_15F1_0C4E_D00D)
}
