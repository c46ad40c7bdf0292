// Order statistics and rank correlation of a campaign's samples (report.md).
#pragma once

#include <vector>

namespace moto::campaign {

/// The p-quantile (0 <= p <= 1) of `sorted` (ascending, non-empty) with linear interpolation
/// between order statistics (Hyndman-Fan type 7: position (n - 1) p).
double quantile(const std::vector<double>& sorted, double p);

/// Ranks 1..n, ties given their mean rank.
std::vector<double> ranks(const std::vector<double>& x);

/// Spearman's rank correlation: Pearson's correlation of the ranks; 0 when either is constant
/// (no ordering to correlate). x, y same length >= 2.
double spearman(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace moto::campaign
