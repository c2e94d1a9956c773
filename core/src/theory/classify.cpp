// The classification of the extremals of a solution by their conjugate points (conjugate.hpp),
// shared by every solver: detail::classifyExtremals.
//
// Where the Jacobi field is known in closed form it is not integrated (the closed forms answer in
// microseconds). Writing δx = ∂x/∂β0 at fixed t, e = e_β0, e⊥ = (−sin β0, cos β0), m0 = V + w(A)·e
// (the minimum-principle margin at A) and J = ẋ × δx as in conjugate.hpp:
//
// Calm and uniform wind. β is constant and x = A + (V e + w) t, so δx = V t e⊥ and
//   J = (V e + w) × V t e⊥ = V t (V + w·e) = V t m0     (a × e⊥ = a·e):
// J = V² t in calm air; it never changes sign for t > 0, so there is no conjugate point.
//
// Linear shear u = −k y, k = V/h (core/MATH.md § A start off the zero-wind line, and
// shear_extremal.hpp). With a = tan β0 and b = tan β = a + k t (t fixed, so ∂b/∂a = 1) the
// closed form
//   y − y0 = h σ (√(1+b²) − √(1+a²)),
//   x − x0 = (h/2) [σ (asinh b − asinh a) − σ a√(1+a²) + 2σ b√(1+a²) − σ b√(1+b²)] − y0 (b − a)
// gives, with σ/√(1+b²) = cos β and σ b/√(1+b²) = sin β,
//   ∂y/∂a = h (sin β − sin β0),
//   ∂x/∂a = (h/2) [cos β − cos β0 + cos β0 (1 + 2ab) − cos β (1 + 2b²)] = h tan β (sin β0 − sin β),
// so δx = (1 + a²) ∂x/∂a = h (sin β − sin β0) / cos²β0 · (−tan β, 1). With ẋ = (V cos β − k y, V sin β),
//   J = h (sin β − sin β0) / cos²β0 · (V cos β − k y + V sin²β / cos β) = V (sin β − sin β0) (h sec β − y) / cos²β0,
// and h sec β − y = (V − k y cos β)/(k cos β) = −1/(k λ_x) = h sec β0 − y0 is constant along the
// extremal (λ_x = −cos β/(V + u cos β) is conserved: the wind does not depend on x). So
//   J(t) = V (sin β(t) − sin β0) (h sec β0 − y0) / cos²β0 = V m0 (sin β − sin β0) / (k cos³β0).
// β increases monotonically on its branch (dβ/dt = k cos²β > 0) without reaching ±π/2, where sin β is
// monotonic, so sin β(t) ≠ sin β0 for t > 0: J keeps the sign of m0 (≈ V m0 t near the start), and
// the linear shear has no conjugate points at all. The vertical extremal β ≡ ∓π/2 is the limit
// cos β0 → 0: δβ = 1, δy = 0, δx = V t, J = V² t.
//
// So in all three a conjugate time never exists, and an extremal is locally optimal exactly when
// m0 > 0 (the margin keeps its sign along any extremal, conjugate.hpp). Other fields (rotation
// included, whose Jacobi field tests/core/theory/conjugate.test.cpp derives in the co-rotating frame) are
// integrated.
//
// A wind that changes with time (core/MATH.md § Winds that change with time) is never one of the
// three (they are stationary): its Jacobi field is integrated with the clock from the departure,
// and the minimum principle is judged by the margin at arrival, whose sign is that of μ all along
// (the margin itself may change sign before B). Nothing is certified there, so no extremal is
// classified globally optimal.
#include "search/solver_detail.hpp"
#include "numerics/task_pool.hpp"

#include "zermelo/theory/conjugate.hpp"

#include <cmath>
#include <vector>

namespace zermelo::detail {

namespace {

bool jacobiInClosedForm(const WindField& field)
{
    return dynamic_cast<const CalmField*>(&field) || dynamic_cast<const UniformField*>(&field)
        || dynamic_cast<const LinearShearField*>(&field);
}

/// A conjugate time this close to the arrival counts as at B, not before it.
constexpr double kAtArrival = 1e-9;

} // namespace

void classifyExtremals(Solution& sol, const Scenario& scenario, const SolverOptions& options)
{
    std::vector<Extremal>& candidates = sol.candidates;
    if (candidates.empty())
        return;
    const int n = static_cast<int>(candidates.size());
    std::vector<char> integrated(candidates.size(), 1);
    if (!jacobiInClosedForm(*scenario.field)) {
        // Two samples: only the conjugate points are wanted, which are found on the steps.
        TaskPool::ofThisThread(options.threads).run(n, [&](int i) {
            Extremal& e = candidates[static_cast<std::size_t>(i)];
            const JacobiField jf = jacobiField(scenario, e, 2);
            integrated[static_cast<std::size_t>(i)] = jf.completed;
            e.conjugateTime = kNaN;
            for (const ConjugatePoint& p : jf.conjugatePoints)
                if (p.time < e.time * (1.0 - kAtArrival)) {
                    e.conjugateTime = p.time;
                    break;
                }
        });
    }
    const double fastest = candidates.front().time;
    for (std::size_t i = 0; i < candidates.size(); ++i) {
        Extremal& e = candidates[i];
        if (!integrated[i]) {
            e.kind = ExtremalClass::Unclassified;
            continue;
        }
        const double margin = scenario.field->stationary() ? startMargin(scenario, e) : arrivalMargin(scenario, e);
        const bool local = margin > 0.0 && !std::isfinite(e.conjugateTime);
        e.kind = local ? ExtremalClass::LocallyOptimal : ExtremalClass::NotLocallyOptimal;
        // The fastest (several where they tie: B on the cut locus of A), when the check certified it.
        if (local && sol.check.certified && e.time <= fastest * (1.0 + kAtArrival))
            e.kind = ExtremalClass::GloballyOptimal;
    }
}

} // namespace zermelo::detail
