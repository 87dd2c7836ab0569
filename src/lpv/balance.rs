//! Matrix balancing (Parlett & Reinsch 1969), used by the run-time matrix exponential and by the
//! eigenvalue routines of the design side.

use nalgebra::DMatrix;

/// Diagonal similarity `D^-1 A D` (powers of two, so exact) that equalises row and column
/// norms (Parlett & Reinsch 1969): the closed loops mix time scales from 1e-2 to 1e5 rad/s, and
/// the QR iteration converges on the balanced matrix where it stalls on the raw one.
pub fn balance(a: &DMatrix<f64>) -> DMatrix<f64> {
    let n = a.nrows();
    let mut b = a.clone();
    let mut d = vec![1.0; n];
    balance_in_place(n, b.as_mut_slice(), &mut d);
    b
}

/// [`balance`] on a column-major `n x n` buffer, in place, allocation-free; `scale` is
/// multiplied by the `D` applied (`A_balanced = D^-1 A D`); start it at ones.
pub fn balance_in_place(n: usize, a: &mut [f64], scale: &mut [f64]) {
    debug_assert_eq!(a.len(), n * n);
    let at = |i: usize, j: usize| i + j * n;
    for _ in 0..100 {
        let mut converged = true;
        for i in 0..n {
            let mut c = 0.0;
            let mut r = 0.0;
            for j in 0..n {
                if j != i {
                    c += a[at(j, i)].abs();
                    r += a[at(i, j)].abs();
                }
            }
            if c == 0.0 || r == 0.0 {
                continue;
            }
            let s = c + r;
            let mut f = 1.0;
            let (mut cc, mut rr) = (c, r);
            while cc < rr / 2.0 {
                cc *= 2.0;
                rr /= 2.0;
                f *= 2.0;
            }
            while cc >= rr * 2.0 {
                cc /= 2.0;
                rr *= 2.0;
                f /= 2.0;
            }
            if (cc + rr) < 0.95 * s {
                converged = false;
                scale[i] *= f;
                for j in 0..n {
                    a[at(i, j)] /= f;
                    a[at(j, i)] *= f;
                }
            }
        }
        if converged {
            break;
        }
    }
}
