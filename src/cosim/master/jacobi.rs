//! The Jacobi transfer: the value of every connection got from all sources before any input
//! is set.

use super::{call_err, Participant};
use crate::cosim::importer::BaseType;
use crate::cosim::plan::Plan;

/// The values of every connection, got from all sources before any input is set (Jacobi).
pub(super) struct JacobiBuffers {
    real: Vec<Vec<f64>>,
}

impl JacobiBuffers {
    pub(super) fn new(plan: &Plan) -> Self {
        JacobiBuffers {
            real: plan
                .links
                .iter()
                .map(|l| vec![0.0; l.from_vrs.len()])
                .collect(),
        }
    }

    pub(super) fn transfer(
        &mut self,
        ps: &mut [Participant],
        plan: &Plan,
        t: f64,
    ) -> Result<(), String> {
        let mut others: Vec<Option<(Vec<bool>, Vec<i32>)>> = vec![None; plan.links.len()];
        for (i, l) in plan.links.iter().enumerate() {
            let p = &mut ps[l.from];
            match l.btype {
                BaseType::Real => {
                    p.slave
                        .get_real_into(&l.from_vrs, &mut self.real[i])
                        .map_err(|e| call_err(p, t, e))?;
                }
                BaseType::Boolean => {
                    let v = p
                        .slave
                        .get_boolean(&l.from_vrs)
                        .map_err(|e| call_err(p, t, e))?;
                    others[i] = Some((v, vec![]));
                }
                BaseType::Integer => {
                    let v = p
                        .slave
                        .get_integer(&l.from_vrs)
                        .map_err(|e| call_err(p, t, e))?;
                    others[i] = Some((vec![], v));
                }
                BaseType::String => {}
            }
        }
        for (i, l) in plan.links.iter().enumerate() {
            let q = &mut ps[l.to];
            match l.btype {
                BaseType::Real => q.slave.set_real(&l.to_vrs, &self.real[i]),
                BaseType::Boolean => q
                    .slave
                    .set_boolean(&l.to_vrs, &others[i].as_ref().unwrap().0),
                BaseType::Integer => q
                    .slave
                    .set_integer(&l.to_vrs, &others[i].as_ref().unwrap().1),
                BaseType::String => continue,
            }
            .map_err(|e| call_err(q, t, e))?;
        }
        Ok(())
    }
}
