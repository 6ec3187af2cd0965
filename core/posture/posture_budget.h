// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <vector>

#include "core/posture/gaussian_process.h"

namespace morphkit {

/// Posture budgeting (thesis 5.1.2, eqs. 5.1-5.2): repeatedly drops the training sample whose
/// leave-one-out prediction is closest to the prediction with all samples, as long as their KL
/// divergence D_KL(p(y_t | X, Y, x_t) || p(y_t | X - x_t, Y - y_t, x_t)) is below `threshold`
/// (nats, summed over the output columns). Both predictives are Gaussian and come in closed form
/// from K^-1 (LOO mean y_t - alpha_t / K^-1_tt, variance 1/K^-1_tt); K^-1 is downdated after each
/// removal. The hyper-parameters stay those of `gp`.
/// @return indices of the kept samples, increasing; at least one sample is always kept.
std::vector<int> posture_budget(const GaussianProcess& gp, double threshold);

}  // namespace morphkit
