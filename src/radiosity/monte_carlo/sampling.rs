//! Random numbers and directions for the Monte Carlo estimate: a seeded SplitMix64 stream
//! per point, and cosine-weighted directions over a hemisphere.
//!
//! SplitMix64 (Steele, Lea and Flood 2014) passes BigCrush, needs eight bytes of state and
//! no dependency; one stream per point, its seed mixed from the run's seed and the point's
//! index, is what makes the answer the same on any number of threads.

use glam::DVec3;

/// A SplitMix64 stream.
#[derive(Debug, Clone)]
pub struct Rng {
    state: u64,
}

const GOLDEN: u64 = 0x9E37_79B9_7F4A_7C15;

impl Rng {
    /// The stream for item `index` of a run seeded with `seed`: both go through the
    /// finaliser, so neighbouring indices start far apart in the sequence.
    pub fn for_item(seed: u64, index: u64) -> Rng {
        let mut r = Rng {
            state: seed ^ mix(index.wrapping_add(1).wrapping_mul(GOLDEN)),
        };
        r.state = r.next_u64();
        r
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(GOLDEN);
        mix(self.state)
    }

    /// Uniform in [0, 1), 53 bits.
    pub fn uniform(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }
}

/// SplitMix64's finaliser (a bijection on u64).
fn mix(mut z: u64) -> u64 {
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// A unit direction over the hemisphere around unit `normal`, with density cos θ / π:
/// the irradiance ∫ L cos θ dω is then π times the mean radiance seen along it.
pub fn cosine_direction(normal: DVec3, rng: &mut Rng) -> DVec3 {
    let (u1, u2) = (rng.uniform(), rng.uniform());
    let r = u1.sqrt();
    let phi = std::f64::consts::TAU * u2;
    let (t, b) = tangent_frame(normal);
    let z = (1.0 - u1).max(0.0).sqrt();
    (t * (r * phi.cos()) + b * (r * phi.sin()) + normal * z).normalize()
}

/// Two unit vectors that make a right-handed orthonormal frame with unit `n` (Duff et al.
/// 2017, branchless).
fn tangent_frame(n: DVec3) -> (DVec3, DVec3) {
    let sign = 1f64.copysign(n.z);
    let a = -1.0 / (sign + n.z);
    let b = n.x * n.y * a;
    (
        DVec3::new(1.0 + sign * n.x * n.x * a, sign * b, -sign * n.x),
        DVec3::new(b, sign + n.y * n.y * a, -n.y),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn streams_are_seeded_per_item() {
        let a: Vec<u64> = (0..4).map(|_| Rng::for_item(7, 3).next_u64()).collect();
        assert!(a.windows(2).all(|w| w[0] == w[1]));
        assert_ne!(
            Rng::for_item(7, 3).next_u64(),
            Rng::for_item(7, 4).next_u64()
        );
        assert_ne!(
            Rng::for_item(7, 3).next_u64(),
            Rng::for_item(8, 3).next_u64()
        );
    }

    #[test]
    fn cosine_directions_have_the_cosine_law_moments() {
        // E[cos θ] = 2/3 and E[cos² θ] = 1/2 under the density cos θ / π.
        let n = DVec3::new(0.3, -0.5, 0.8).normalize();
        let mut rng = Rng::for_item(1, 0);
        let k = 200_000;
        let (mut s1, mut s2) = (0.0, 0.0);
        for _ in 0..k {
            let d = cosine_direction(n, &mut rng);
            assert!((d.length() - 1.0).abs() < 1e-12);
            let c = d.dot(n);
            assert!(c >= 0.0);
            s1 += c;
            s2 += c * c;
        }
        let (m1, m2) = (s1 / k as f64, s2 / k as f64);
        // Standard errors: sqrt(1/18 / k) = 5.3e-4 and sqrt(1/12 / k) = 6.5e-4.
        assert!((m1 - 2.0 / 3.0).abs() < 2.5e-3, "{m1}");
        assert!((m2 - 0.5).abs() < 3e-3, "{m2}");
    }

    #[test]
    fn tangent_frames_are_orthonormal() {
        for n in [
            DVec3::Z,
            DVec3::NEG_Z,
            DVec3::X,
            DVec3::new(1.0, 2.0, -3.0).normalize(),
        ] {
            let (t, b) = tangent_frame(n);
            for (u, v) in [(t, b), (t, n), (b, n)] {
                assert!(u.dot(v).abs() < 1e-12);
            }
            assert!((t.cross(b) - n).length() < 1e-12);
        }
    }
}
