// Input checks shared by the backends (internal header).
#pragma once

#include "pushbench/qp/qp.hpp"

namespace pb::qp::detail {

// Sizes consistent (H n x n, A_eq m_eq x n, ...) and every entry finite.
bool validProblem(const Problem& p);
// Size `result` for whatever sizes can be read off a (possibly invalid)
// problem, zero-filled, so a failed solve never leaves garbage or NaN.
void sizeResultFor(const Problem& p, Result& result);

}  // namespace pb::qp::detail
