//! Cubic polynomials in power form: the blending functions of the seed.

/// A polynomial of degree ≤ 3, `c[0] + c[1]·u + c[2]·u² + c[3]·u³`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Poly3(pub [f64; 4]);

impl Poly3 {
    /// Value at `u` (Horner).
    pub fn eval(&self, u: f64) -> f64 {
        let c = &self.0;
        ((c[3] * u + c[2]) * u + c[1]) * u + c[0]
    }

    /// Second derivative at `u`.
    pub fn second_derivative(&self, u: f64) -> f64 {
        2.0 * self.0[2] + 6.0 * self.0[3] * u
    }

    /// The mirrored polynomial `u ↦ p(1 − u)` (the seed's `B_R` end sections).
    pub fn mirrored(&self) -> Poly3 {
        // (1 − u)^k expanded with binomial coefficients and alternating signs.
        const BINOM: [[f64; 4]; 4] = [
            [1.0, 0.0, 0.0, 0.0],
            [1.0, -1.0, 0.0, 0.0],
            [1.0, -2.0, 1.0, 0.0],
            [1.0, -3.0, 3.0, -1.0],
        ];
        let mut out = [0.0; 4];
        for (k, row) in BINOM.iter().enumerate() {
            for (j, b) in row.iter().enumerate() {
                out[j] += self.0[k] * b;
            }
        }
        Poly3(out)
    }

    /// The Lagrange basis polynomial that is 1 at `nodes[i]` and 0 at the other nodes
    /// (at most four nodes): the seed's `B_i(u)` built from its product formula.
    pub(crate) fn lagrange(nodes: &[f64], i: usize) -> Poly3 {
        let mut c = [1.0, 0.0, 0.0, 0.0];
        let mut denominator = 1.0;
        for (j, &r) in nodes.iter().enumerate().filter(|(j, _)| *j != i) {
            // multiply by (u − r)
            let mut next = [0.0; 4];
            for k in 0..4 {
                next[k] -= r * c[k];
                if k + 1 < 4 {
                    next[k + 1] += c[k];
                }
            }
            c = next;
            denominator *= nodes[i] - nodes[j];
        }
        Poly3(c.map(|v| v / denominator))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mirror_matches_substitution() {
        let p = Poly3([0.5, -2.0, 3.0, 7.0]);
        let m = p.mirrored();
        for u in [-1.0, 0.0, 0.3, 1.0, 2.5] {
            assert!((m.eval(u) - p.eval(1.0 - u)).abs() < 1e-12);
        }
    }

    #[test]
    fn lagrange_matches_seed_b2() {
        // B2(u) = (u+1)(u−1)(u−2) / ((1)(−1)(−2))
        let b2 = Poly3::lagrange(&[-1.0, 0.0, 1.0, 2.0], 1);
        for u in [-1.5, -0.3, 0.0, 0.7, 1.9] {
            let seed = (u + 1.0) * (u - 1.0) * (u - 2.0) / 2.0;
            assert!((b2.eval(u) - seed).abs() < 1e-12);
        }
        assert!((b2.second_derivative(0.5) - (6.0 * 0.5 - 4.0) / 2.0).abs() < 1e-12);
    }
}
