#include "moto/io/finite_output.hpp"

#include <cmath>

#include "moto/io/input_error.hpp"
#include "moto/io/number_format.hpp"

namespace moto::io {

namespace {
// The inputs are finite and in range (the readers check them), so a non-finite result means the
// inputs drove the computation beyond the double range: an input problem, reported as such.
std::string refusal(double v) {
  return "the result is " + format_number(v) +
         "; nothing written: the inputs drive the computation beyond the double range (check extreme values)";
}
}  // namespace

void require_finite_row(const std::string& file, std::size_t row, const Eigen::Ref<const Eigen::VectorXd>& values,
                        const std::vector<std::string>& columns) {
  for (Eigen::Index c = 0; c < values.size(); ++c)
    if (!std::isfinite(values(c))) {
      const std::string name = static_cast<std::size_t>(c) < columns.size() ? columns[static_cast<std::size_t>(c)] : std::to_string(c);
      throw InputError(file, "row " + std::to_string(row) + ", column '" + name + "'", refusal(values(c)));
    }
}

void require_finite_matrix(const std::string& file, const std::string& key, const Eigen::Ref<const Eigen::MatrixXd>& M) {
  for (Eigen::Index i = 0; i < M.rows(); ++i)
    for (Eigen::Index j = 0; j < M.cols(); ++j)
      if (!std::isfinite(M(i, j)))
        throw InputError(file, key + "[" + std::to_string(i) + "][" + std::to_string(j) + "]", refusal(M(i, j)));
}

}  // namespace moto::io
