// The nearest motion to a wanted one that keeps every contact: the small quadratic
// program at the heart of the compliant slide (compliant_slide.hpp).
#pragma once

#include <Eigen/Core>
#include <vector>

namespace dp::plan {

using Vector6d = Eigen::Matrix<double, 6, 1>;

// min |u - desired|^2 subject to rows[i] . u >= bounds[i], solved exactly by the dual
// active-set method of Goldfarb and Idnani (identity Hessian): from the unconstrained
// minimum, the most violated row joins the active set, and a row whose multiplier would
// turn negative leaves it. Six variables leave at most six rows active, so each step
// solves a system of at most six unknowns, however many rows there are.
//
// Why not the simpler Hildreth iteration it replaces: the rows of a slide come from
// triangle pairs of the same few faces and are nearly parallel, where coordinate ascent
// crawls (half of the slide's projections had not converged after 200 sweeps of some
// 130 rows, 15 % of a rolled tenon's planning time).
//
// When the rows contradict each other (no u satisfies them all) the motion reached when
// that is found is returned: the slide certifies every step it takes, so an inexact
// answer costs a step, never a collision.
Vector6d project_onto_contacts(const Vector6d &desired, const std::vector<Vector6d> &rows,
                               const std::vector<double> &bounds);

}  // namespace dp::plan
