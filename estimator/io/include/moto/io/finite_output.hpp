// The check every writer makes before it writes: no NaN or inf in an output (docs/reliability.md,
// "nothing wrong accepted"). A non-finite result is refused with the first bad row and column, and
// nothing is written.
#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <string>
#include <vector>

namespace moto::io {

/// InputError(file, "row <row>, column '<columns[c]>'", ...) for the first non-finite entry of the
/// data row `values` [columns.size()] at file row `row` (1 = the header, so data rows start at 2).
void require_finite_row(const std::string& file, std::size_t row, const Eigen::Ref<const Eigen::VectorXd>& values,
                        const std::vector<std::string>& columns);

/// InputError(file, "<key>[i][j]", ...) for the first non-finite entry of the matrix M (JSON outputs).
void require_finite_matrix(const std::string& file, const std::string& key, const Eigen::Ref<const Eigen::MatrixXd>& M);

}  // namespace moto::io
