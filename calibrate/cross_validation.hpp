// Fitting a model's free parameters to a set of cases, and leave-one-out cross-validation of
// that fit (Hastie, Tibshirani & Friedman, "The Elements of Statistical Learning", 2nd ed.,
// sec. 7.10): each case is left out in turn, the parameters are fitted to the others and the
// left-out case is predicted with them, so its error is one the fit never saw.
//
// The misfit of a case is its relative error per target, e = (predicted - measured) / measured;
// the fit minimises the sum of e^2 over cases and targets. Parameter uncertainty: the jackknife
// standard error of the leave-one-out estimates, sqrt((n - 1) / n * sum (theta_i - mean)^2)
// (Efron & Tibshirani, "An Introduction to the Bootstrap", 1993, sec. 11.2).
#pragma once

#include "calibrate/bounded_minimise.hpp"

#include <functional>
#include <span>
#include <vector>

namespace blunt::calibrate {

struct FitProblem {
  size_t parameters = 0;
  std::vector<std::vector<double>> measured; // [case][target]
  // predicted value of `target` of `case_index` at unit coordinates u
  std::function<double(size_t case_index, size_t target, std::span<const double> u)> predict;
  std::vector<std::vector<double>> starts; // unit coordinates to start the optimiser from
};

// Relative errors [target] of one case at u.
std::vector<double> relative_errors(const FitProblem& p, size_t case_index,
                                    std::span<const double> u);

Minimum fit_cases(const FitProblem& p, const std::vector<size_t>& cases);

struct CrossValidation {
  std::vector<std::vector<double>> held_out;  // [case][target] relative error, case left out
  std::vector<std::vector<double>> u_without; // [case] the fit without that case
  Minimum all;                                // the fit to every case
  std::vector<double> jackknife_se_u;         // per parameter, in unit coordinates
};

CrossValidation leave_one_out(const FitProblem& p);

// The reference without a model: each case's targets predicted, held out, by the geometric
// mean of the other cases' measured values (the arithmetic mean for a target with a value
// <= 0). A model that does not beat it has learnt nothing from the covariates that the
// measurements' average does not already hold. Returns relative errors [case][target].
std::vector<std::vector<double>>
held_out_mean_errors(const std::vector<std::vector<double>>& measured);

// The jackknife standard error of one parameter from its leave-one-out estimates.
double jackknife_standard_error(const std::vector<double>& estimates);

} // namespace blunt::calibrate
