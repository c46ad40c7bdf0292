// moto_fuzz: in-process mutation fuzzing of moto's input parsers (docs/reliability.md, "Fuzzing").
// One target per parser: vehicle, scenario, sensor, weights, gains (JSON), log (CSV). Each run
// mutates a seed (a shipped file) with a deterministic generator (splitmix64 from --seed) and
// hands the bytes to the parser; the contract is that a parser either returns or throws
// moto::InputError. Anything else is a finding: another exception type is counted and printed,
// a crash ends the process (non-zero exit, and ASan/UBSan say where in a sanitizer build).
//
//   moto_fuzz --target vehicle --runs 1000000 --seed 1 [--max-seconds S] FILE...
// prints "moto_fuzz <target>: <runs> executions, <refused> InputError, <other> other exceptions,
// <s> s" and exits 1 when other > 0.
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <functional>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "moto/estimator/sensors.hpp"
#include "moto/io/gain_io.hpp"
#include "moto/io/input_error.hpp"
#include "moto/io/log_csv.hpp"
#include "moto/io/sensor_loader.hpp"
#include "moto/io/vehicle_loader.hpp"
#include "moto/io/weights_loader.hpp"
#include "moto/rider/scenario.hpp"

namespace {

// splitmix64: small, fast, identical on every platform (std:: distributions are not).
struct Rng {
  std::uint64_t s;
  std::uint64_t next() {
    std::uint64_t z = (s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  std::size_t below(std::size_t n) { return n == 0 ? 0 : static_cast<std::size_t>(next() % n); }
};

// Tokens that stress number parsing, structure and encodings.
const std::vector<std::string> kTokens = {
    "1e308", "-1e308", "1e400", "-1e400", "nan", "inf", "-inf", "0x10", "1e300", "0", "-0", "1", "-1", "2.0",
    "9223372036854775808", "-9223372036854775809", "1e-320", "\"", "[", "]", "{", "}", "=", ",", ":", "\n", "#",
    "[[", "]]", "\xEF\xBB\xBF", "\xFF", "\\u0000", "true", "null", "[]", "{}", " ", ".", "e", "+", "\r\n"};

std::string mutate(const std::string& seed, Rng& rng) {
  std::string s = seed;
  const std::size_t n_mut = 1 + rng.below(4);
  for (std::size_t m = 0; m < n_mut; ++m) {
    const std::size_t pos = rng.below(s.size() + 1);
    switch (rng.below(6)) {
      case 0:  // overwrite one byte
        if (!s.empty()) s[rng.below(s.size())] = static_cast<char>(rng.below(256));
        break;
      case 1:  // delete a range
        if (!s.empty()) s.erase(rng.below(s.size()), 1 + rng.below(16));
        break;
      case 2:  // insert a token
        s.insert(pos, kTokens[rng.below(kTokens.size())]);
        break;
      case 3: {  // replace the number at a random digit by a token
        const std::size_t d = s.find_first_of("0123456789", rng.below(s.size() + 1));
        if (d == std::string::npos) break;
        const std::size_t e = s.find_first_not_of("0123456789.eE+-", d);
        s.replace(d, (e == std::string::npos ? s.size() : e) - d, kTokens[rng.below(10)]);
        break;
      }
      case 4: {  // duplicate a line
        const std::size_t b = s.rfind('\n', pos == 0 ? 0 : pos - 1);
        const std::size_t start = b == std::string::npos ? 0 : b + 1;
        const std::size_t e = s.find('\n', start);
        s.insert(start, s.substr(start, (e == std::string::npos ? s.size() : e + 1) - start));
        break;
      }
      default:  // truncate
        s.resize(pos);
        break;
    }
  }
  return s;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("moto_fuzz: cannot read seed " + path);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

// The parser of a target: text (and the seed's path, for relative references) -> parse or throw.
using Parser = std::function<void(const std::string& text, const std::string& seed_path)>;

std::string dir_of(const std::string& path) {
  const std::size_t slash = path.rfind('/');
  return slash == std::string::npos ? "." : path.substr(0, slash);
}

Parser parser_for(const std::string& target) {
  using namespace moto;
  if (target == "vehicle") return [](const std::string& t, const std::string&) { io::load_vehicle_from_string(t, "fuzz.toml"); };
  if (target == "sensor") return [](const std::string& t, const std::string&) { io::load_sensor_set_from_string(t, "fuzz.toml"); };
  if (target == "weights") return [](const std::string& t, const std::string&) { io::load_weights_from_string(t, "fuzz.toml"); };
  if (target == "gains") return [](const std::string& t, const std::string&) { io::parse_gain_json(t, "fuzz.json"); };
  if (target == "scenario")
    return [](const std::string& t, const std::string& seed) { rider::load_scenario_from_string(t, "fuzz.toml", dir_of(seed)); };
  if (target == "log") {
    // The columns of the imu sensor set's log (README, Log CSV), as `moto estimate` asks for them.
    static const std::vector<io::ColumnSpec> cols = {{"f_x", "m/s^2"}, {"f_y", "m/s^2"}, {"f_z", "m/s^2"}, {"w_x", "rad/s"},
                                                     {"w_y", "rad/s"}, {"w_z", "rad/s"}, {"tau", "N m"}, {"tau_D", "N m"}};
    return [](const std::string& t, const std::string&) { io::parse_log_csv(t, "fuzz.csv", cols); };
  }
  throw std::runtime_error("moto_fuzz: unknown --target " + target + "; allowed: vehicle, scenario, sensor, weights, gains, log");
}

}  // namespace

int main(int argc, char** argv) {
  std::string target;
  long runs = 1000;
  std::uint64_t seed = 1;
  double max_seconds = 1e9;
  std::vector<std::string> seeds;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--target" && i + 1 < argc) target = argv[++i];
    else if (a == "--runs" && i + 1 < argc) runs = std::atol(argv[++i]);
    else if (a == "--seed" && i + 1 < argc) seed = std::strtoull(argv[++i], nullptr, 10);
    else if (a == "--max-seconds" && i + 1 < argc) max_seconds = std::atof(argv[++i]);
    else seeds.push_back(a);
  }
  if (target.empty() || seeds.empty() || runs <= 0) {
    std::cerr << "usage: moto_fuzz --target NAME [--runs N] [--seed S] [--max-seconds S] SEED_FILE...\n";
    return 2;
  }
  const Parser parse = parser_for(target);
  std::vector<std::string> corpus;
  for (const std::string& f : seeds) corpus.push_back(read_file(f));
  Rng rng{seed};
  long done = 0, refused = 0, other = 0;
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  for (; done < runs; ++done) {
    if ((done & 63) == 0 && elapsed() > max_seconds) break;
    const std::size_t which = rng.below(corpus.size());
    const std::string input = mutate(corpus[which], rng);
    try {
      parse(input, seeds[which]);
    } catch (const moto::InputError&) {
      ++refused;
    } catch (const std::exception& e) {
      if (++other <= 5) std::cerr << "moto_fuzz " << target << ": run " << done << ": non-InputError exception: " << e.what() << "\n";
    } catch (...) {
      if (++other <= 5) std::cerr << "moto_fuzz " << target << ": run " << done << ": unknown exception\n";
    }
  }
  std::cout << "moto_fuzz " << target << ": " << done << " executions, " << refused << " InputError, " << other
            << " other exceptions, " << elapsed() << " s\n";
  return other == 0 ? 0 : 1;
}
