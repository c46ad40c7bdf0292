// Shared emitters of the C observer headers (gain_header.hpp; docs/observer.md sec. 7, "C header"):
// labels, the precomposed discrete step matrices, labelled constant arrays with their memory
// bookkeeping, the one C99 row loop of every step, and the memory/cost summary comment.
#pragma once

#include <functional>
#include <iosfwd>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "moto/estimator/observer/augmentation.hpp"
#include "moto/estimator/sensors.hpp"

namespace moto::io::cheader {

std::string num(double x);  ///< %.17g: round-trips a double

struct Labels {
  std::vector<std::string> name, unit;
};
Labels state_labels();                                     ///< the 14 states
Labels augmented_state_labels(const obs::Augmentation& a);  ///< 14 states, then the disturbances
/// The augmentation's comment lines: with a rolling-resistance prior (docs/observer.md sec. 11.7) the
/// f_r0 and range that the header's X*, u*, y* and matrices were designed with (the model's added
/// rolling resistance; the disturbance is the resistance beyond f_r0 (F_fz + F_rz)); when the
/// augmentation asks for the time-varying gain (prior_std, sec. 11.1), which a header does not carry,
/// that it runs the steady gain L. Empty for neither.
std::string augmentation_note(const obs::Augmentation& a);
Labels input_labels();
Labels output_labels(const SensorSet& s);
Labels speed_labels(const std::vector<double>& speeds, const std::string& unit);  ///< "80 km/h [unit]" per grid speed [m/s]
/// Throws std::invalid_argument unless P is a C identifier.
void check_prefix(const std::string& P);

/// A discrete observer at one speed, precomposed exactly as the C++ runtimes do
/// (obs::DiscreteObserver, obs::AugmentedDiscreteObserver; docs/observer.md sec. 5 and 11):
/// ILC = I - L C, PHI = ILC AD, GAMMA_U = ILC BD, LD = L D. nz states, m outputs.
struct StepPoint {
  double speed = 0.0;                       ///< [m/s]
  Eigen::VectorXd X_star, u_star, y_star;   ///< 14, 4, m
  Eigen::MatrixXd PHI, ILC, GAMMA_U, L, LD;  ///< nz x nz, nz x nz, nz x 4, nz x m, nz x 4
};
StepPoint precompose(double speed, const Eigen::VectorXd& X_star, const Eigen::VectorXd& u_star,
                     const Eigen::VectorXd& y_star, const Eigen::MatrixXd& Ad, const Eigen::MatrixXd& Bd,
                     const Eigen::MatrixXd& L, const Eigen::MatrixXd& C, const Eigen::MatrixXd& D);

/// Dimensions of a header: nx = 14 estimated states, na disturbances, nz = nx + na, ns grid speeds.
struct Dims {
  int nx = 14, nu = 4, ny = 0, na = 0, ns = 1;
  int nz() const { return nx + na; }
  /// Matrix entries one step reads per grid point: PHI, GAMMA_U, L, LD (sample 0: ILC for PHI,
  /// no GAMMA_U), i.e. the step's multiply-adds.
  long step_entries() const { return static_cast<long>(nz()) * (nz() + 2 * nu + ny); }
};

/// Constant arrays `static const double PREFIX_NAME[...]`, rows labelled with names and units,
/// each checked finite (InputError(source, "NAME[k][i][j]", ...)); counts the doubles written.
class ArrayWriter {
 public:
  ArrayWriter(std::string prefix, std::string source) : P_(std::move(prefix)), source_(std::move(source)) {}
  void vector(const std::string& name, const Eigen::VectorXd& v, const Labels& rows, const std::string& what);
  void matrix(const std::string& name, const Eigen::MatrixXd& M, const Labels& rows, const Labels& cols,
              const std::string& what, const std::string& unit_rule);
  /// NAME[grid.size()][rows][cols]: one matrix per grid speed.
  void stack(const std::string& name, const std::vector<Eigen::MatrixXd>& Ms, const Labels& grid, const Labels& rows,
             const Labels& cols, const std::string& what, const std::string& unit_rule);
  std::string text() const { return os_.str(); }
  long doubles() const { return doubles_; }

 private:
  void check_finite(const std::string& name, const Eigen::MatrixXd& M, int k) const;
  void header(const std::string& what, const std::string& dims, const Labels& cols, const std::string& unit_rule);
  void rows(const Eigen::MatrixXd& M, const Labels& rows, const std::string& indent);
  std::string P_, source_;
  std::ostringstream os_;
  long doubles_ = 0;
};

/// The C99 loop shared by every step: zn = combine of the four row sums
///   sx = M z, sp = GAMMA_U dup (if u_prev), sy = L dy, su = LD du,
/// `entry(name)` giving the C expression of entry [i][j] of "M", "GAMMA_U", "L" or "LD"
/// (a plain array or a blend of two grid points), `combine` the expression of zn[i] in sx, sp,
/// sy, su (the C++ runtime's grouping of the sums).
void emit_row_loop(std::ostream& os, const std::string& P, const std::function<std::string(const std::string&)>& entry,
                   const std::string& combine);

/// Comment lines (" * ...") with the memory and per-step cost of a header: all constant arrays
/// (`array_doubles`), those the step reads, the caller's state and the step's stack.
std::string cost_comment(const Dims& d, long array_doubles, bool scheduled);

}  // namespace moto::io::cheader
