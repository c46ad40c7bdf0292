// TomlReader: strict getters over toml++ with "file: key: found; allowed: ..." refusals.
#include "moto/io/toml_reader.hpp"

#include "moto/io/input_file.hpp"
#include "moto/io/number_format.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace moto::io {

// ---------------------------------------------------------------------------------------------
// Range

bool Range::contains(double x) const {
  if (!std::isfinite(x)) return false;
  const bool above = lo_closed ? x >= lo : x > lo;
  const bool below = hi_closed ? x <= hi : x < hi;
  return above && below;
}

namespace {

std::string fmt(double x) { return format_short(x, 10); }  // a value quoted in a message

std::string with_unit(std::string s, std::string_view unit) {
  if (!unit.empty()) {
    s += ' ';
    s += unit;
  }
  return s;
}

}  // namespace

std::string Range::describe(std::string_view unit) const {
  const bool unbounded = std::isinf(lo) && lo < 0 && std::isinf(hi) && hi > 0;
  if (unbounded) return unit.empty() ? "any finite number" : "any finite number (" + std::string(unit) + ")";
  std::string s = "a finite number in ";
  s += (lo_closed && std::isfinite(lo)) ? '[' : '(';
  s += fmt(lo) + ", " + fmt(hi);
  s += (hi_closed && std::isfinite(hi)) ? ']' : ')';
  return with_unit(s, unit);
}

// ---------------------------------------------------------------------------------------------
// Document and bookkeeping

struct TomlReader::Doc {
  std::string file;
  toml::table root;
  std::vector<const toml::table*> tables;                 // registry; readers hold an index
  std::map<std::string, std::vector<std::string>> asked;  // table path -> keys asked, first-ask order
  std::set<std::string> asked_full;                       // dotted paths asked for
  std::set<std::string> entered;                          // dotted paths read as tables

  std::size_t register_table(const toml::table* t) {
    tables.push_back(t);
    return tables.size() - 1;
  }
};

namespace {

std::string type_name(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a floating-point number";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::date: return "a date";
    case toml::node_type::time: return "a time";
    case toml::node_type::date_time: return "a date-time";
    default: return "an empty value";
  }
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) {
    if (!s.empty()) s += ", ";
    s += x;
  }
  return s.empty() ? "(none)" : s;
}

std::string quote(const std::string& s) { return "\"" + s + "\""; }

}  // namespace

TomlReader::TomlReader(std::shared_ptr<Doc> doc, std::size_t table_id, std::string path)
    : doc_(std::move(doc)), table_id_(table_id), path_(std::move(path)) {}

TomlReader TomlReader::from_string(std::string_view text, const std::string& source_name) {
  auto doc = std::make_shared<Doc>();
  doc->file = source_name;
  try {
    doc->root = toml::parse(text, std::string_view(source_name));
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    std::ostringstream os;
    os << "TOML syntax error at line " << b.line << ", column " << b.column << ": " << e.description();
    throw InputError(source_name, "", os.str());
  }
  const std::size_t id = doc->register_table(&doc->root);
  doc->entered.insert("");
  return TomlReader(std::move(doc), id, "");
}

TomlReader TomlReader::from_file(const std::string& path) {
  return from_string(read_input_file(path), path);  // directory, missing file, BOM: input_file.hpp
}

const std::string& TomlReader::file() const { return doc_->file; }

std::string TomlReader::key_path(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

bool TomlReader::has(std::string_view key) const { return doc_->tables[table_id_]->get(key) != nullptr; }

namespace {
// Record that `key` of table `path` was asked for, and return its node (null when absent).
const toml::node* ask(TomlReader::Doc& doc, std::size_t table_id, const std::string& path,
                      std::string_view key, const std::string& full) {
  auto& keys = doc.asked[path];
  if (std::find(keys.begin(), keys.end(), key) == keys.end()) keys.emplace_back(key);
  doc.asked_full.insert(full);
  return doc.tables[table_id]->get(key);
}

// Number from an integer or floating-point node; nullopt for any other type.
std::optional<double> as_number(const toml::node& n) {
  if (const auto* f = n.as_floating_point()) return f->get();
  if (const auto* i = n.as_integer()) return static_cast<double>(i->get());
  return std::nullopt;
}
}  // namespace

[[noreturn]] void TomlReader::fail(std::string_view key, const std::string& message) const {
  const std::string full = key_path(key);
  ask(*doc_, table_id_, path_, key, full);
  throw InputError(doc_->file, full, message);
}

// --- sub-tables -------------------------------------------------------------------------------

std::optional<TomlReader> TomlReader::optional_table(std::string_view key) const {
  const std::string full = key_path(key);
  const toml::node* n = ask(*doc_, table_id_, path_, key, full);
  if (!n) return std::nullopt;
  const toml::table* t = n->as_table();
  if (!t) throw InputError(doc_->file, full, "got " + type_name(*n) + "; allowed: a table [" + full + "]");
  doc_->entered.insert(full);
  return TomlReader(doc_, doc_->register_table(t), full);
}

TomlReader TomlReader::table(std::string_view key) const {
  auto t = optional_table(key);
  if (!t) throw InputError(doc_->file, key_path(key), "missing required table [" + key_path(key) + "]");
  return *t;
}

std::vector<TomlReader> TomlReader::table_array(std::string_view key, std::size_t min_count) const {
  const std::string full = key_path(key);
  const toml::node* n = ask(*doc_, table_id_, path_, key, full);
  std::vector<TomlReader> out;
  const std::string allowed = "an array of at least " + std::to_string(min_count) + " tables [[" + full + "]]";
  if (!n) {
    if (min_count > 0) throw InputError(doc_->file, full, "missing required key; allowed: " + allowed);
    return out;
  }
  const toml::array* a = n->as_array();
  if (!a) throw InputError(doc_->file, full, "got " + type_name(*n) + "; allowed: " + allowed);
  if (a->size() < min_count)
    throw InputError(doc_->file, full, "got " + std::to_string(a->size()) + " tables; allowed: " + allowed);
  for (std::size_t i = 0; i < a->size(); ++i) {
    const std::string elem = full + "[" + std::to_string(i) + "]";
    const toml::table* t = (*a)[i].as_table();
    if (!t) throw InputError(doc_->file, elem, "got " + type_name((*a)[i]) + "; allowed: a table");
    doc_->entered.insert(elem);
    out.push_back(TomlReader(doc_, doc_->register_table(t), elem));
  }
  return out;
}

// --- numbers ----------------------------------------------------------------------------------

namespace {
double check_number(const std::string& file, const std::string& full, const toml::node& n, const Range& allowed,
                    std::string_view unit) {
  const auto x = as_number(n);
  if (!x) throw InputError(file, full, "got " + type_name(n) + "; allowed: " + allowed.describe(unit));
  if (!allowed.contains(*x)) throw InputError(file, full, "got " + fmt(*x) + "; allowed: " + allowed.describe(unit));
  return *x;
}
}  // namespace

std::optional<double> TomlReader::optional_number(std::string_view key, const Range& allowed,
                                                  std::string_view unit) const {
  const std::string full = key_path(key);
  const toml::node* n = ask(*doc_, table_id_, path_, key, full);
  if (!n) return std::nullopt;
  return check_number(doc_->file, full, *n, allowed, unit);
}

double TomlReader::number(std::string_view key, const Range& allowed, std::string_view unit) const {
  const auto x = optional_number(key, allowed, unit);
  if (!x) throw InputError(doc_->file, key_path(key), "missing required key; allowed: " + allowed.describe(unit));
  return *x;
}

double TomlReader::number_or(std::string_view key, double fallback, const Range& allowed,
                             std::string_view unit) const {
  return optional_number(key, allowed, unit).value_or(fallback);
}

std::int64_t TomlReader::integer_or(std::string_view key, std::int64_t fallback, std::int64_t lo,
                                    std::int64_t hi) const {
  const std::string full = key_path(key);
  const toml::node* n = ask(*doc_, table_id_, path_, key, full);
  const std::string allowed = "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  if (!n) return fallback;
  const auto* i = n->as_integer();
  if (!i) throw InputError(doc_->file, full, "got " + type_name(*n) + "; allowed: " + allowed);
  const std::int64_t v = i->get();
  if (v < lo || v > hi) throw InputError(doc_->file, full, "got " + std::to_string(v) + "; allowed: " + allowed);
  return v;
}

std::int64_t TomlReader::integer(std::string_view key, std::int64_t lo, std::int64_t hi) const {
  if (!has(key))
    throw InputError(doc_->file, key_path(key),
                     "missing required key; allowed: an integer in [" + std::to_string(lo) + ", " +
                         std::to_string(hi) + "]");
  return integer_or(key, 0, lo, hi);
}

std::vector<double> TomlReader::numbers(std::string_view key, const Range& allowed, std::string_view unit,
                                        std::size_t min_size, std::size_t max_size) const {
  const std::string full = key_path(key);
  const toml::node* n = ask(*doc_, table_id_, path_, key, full);
  std::string size_text = max_size == std::numeric_limits<std::size_t>::max()
                              ? "at least " + std::to_string(min_size)
                              : (min_size == max_size ? std::to_string(min_size)
                                                      : std::to_string(min_size) + " to " + std::to_string(max_size));
  const std::string what = "an array of " + size_text + " numbers, each " + allowed.describe(unit);
  if (!n) throw InputError(doc_->file, full, "missing required key; allowed: " + what);
  const toml::array* a = n->as_array();
  if (!a) throw InputError(doc_->file, full, "got " + type_name(*n) + "; allowed: " + what);
  if (a->size() < min_size || a->size() > max_size)
    throw InputError(doc_->file, full, "got " + std::to_string(a->size()) + " elements; allowed: " + what);
  std::vector<double> out;
  out.reserve(a->size());
  for (std::size_t i = 0; i < a->size(); ++i)
    out.push_back(check_number(doc_->file, full + "[" + std::to_string(i) + "]", (*a)[i], allowed, unit));
  return out;
}

Eigen::MatrixXd TomlReader::matrix(std::string_view key, Eigen::Index rows, Eigen::Index cols,
                                   const Range& allowed, std::string_view unit) const {
  const std::string full = key_path(key);
  const toml::node* n = ask(*doc_, table_id_, path_, key, full);
  const std::string what = "a " + std::to_string(rows) + "x" + std::to_string(cols) + " matrix as " +
                           std::to_string(rows) + " arrays (rows) of " + std::to_string(cols) + " numbers, each " +
                           allowed.describe(unit);
  if (!n) throw InputError(doc_->file, full, "missing required key; allowed: " + what);
  const toml::array* a = n->as_array();
  if (!a) throw InputError(doc_->file, full, "got " + type_name(*n) + "; allowed: " + what);
  if (static_cast<Eigen::Index>(a->size()) != rows)
    throw InputError(doc_->file, full, "got " + std::to_string(a->size()) + " rows; allowed: " + what);
  Eigen::MatrixXd M(rows, cols);
  for (Eigen::Index i = 0; i < rows; ++i) {
    const std::string row_key = full + "[" + std::to_string(i) + "]";
    const toml::node& rn = (*a)[static_cast<std::size_t>(i)];
    const toml::array* r = rn.as_array();
    if (!r) throw InputError(doc_->file, row_key, "got " + type_name(rn) + " as a row; allowed: " + what);
    if (static_cast<Eigen::Index>(r->size()) != cols)
      throw InputError(doc_->file, row_key, "got " + std::to_string(r->size()) + " columns; allowed: " + what);
    for (Eigen::Index j = 0; j < cols; ++j)
      M(i, j) = check_number(doc_->file, row_key + "[" + std::to_string(j) + "]", (*r)[static_cast<std::size_t>(j)],
                             allowed, unit);
  }
  return M;
}

Eigen::Matrix3d TomlReader::matrix3(std::string_view key, const Range& allowed, std::string_view unit) const {
  return matrix(key, 3, 3, allowed, unit);
}

Eigen::Vector3d TomlReader::vector3(std::string_view key, const Range& allowed, std::string_view unit) const {
  const auto v = numbers(key, allowed, unit, 3, 3);
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

// --- other scalars ----------------------------------------------------------------------------

bool TomlReader::boolean_or(std::string_view key, bool fallback) const {
  const std::string full = key_path(key);
  const toml::node* n = ask(*doc_, table_id_, path_, key, full);
  if (!n) return fallback;
  const auto* b = n->as_boolean();
  if (!b) throw InputError(doc_->file, full, "got " + type_name(*n) + "; allowed: true or false");
  return b->get();
}

bool TomlReader::boolean(std::string_view key) const {
  if (!has(key)) throw InputError(doc_->file, key_path(key), "missing required key; allowed: true or false");
  return boolean_or(key, false);
}

namespace {
std::optional<std::string> get_string(TomlReader::Doc& doc, std::size_t id, const std::string& path,
                                      std::string_view key, const std::string& full, const std::string& allowed) {
  const toml::node* n = ask(doc, id, path, key, full);
  if (!n) return std::nullopt;
  const auto* s = n->as_string();
  if (!s) throw InputError(doc.file, full, "got " + type_name(*n) + "; allowed: " + allowed);
  return s->get();
}
}  // namespace

std::string TomlReader::string(std::string_view key, bool allow_empty) const {
  const std::string full = key_path(key);
  const std::string allowed = allow_empty ? "a string" : "a non-empty string";
  const auto s = get_string(*doc_, table_id_, path_, key, full, allowed);
  if (!s) throw InputError(doc_->file, full, "missing required key; allowed: " + allowed);
  if (s->empty() && !allow_empty) throw InputError(doc_->file, full, "got an empty string; allowed: " + allowed);
  return *s;
}

std::string TomlReader::string_or(std::string_view key, const std::string& fallback) const {
  const std::string full = key_path(key);
  return get_string(*doc_, table_id_, path_, key, full, "a string").value_or(fallback);
}

std::string TomlReader::choice_or(std::string_view key, const std::string& fallback,
                                  const std::vector<std::string>& allowed) const {
  const std::string full = key_path(key);
  const std::string what = "one of " + join(allowed);
  const auto s = get_string(*doc_, table_id_, path_, key, full, what);
  if (!s) return fallback;
  if (std::find(allowed.begin(), allowed.end(), *s) == allowed.end())
    throw InputError(doc_->file, full, "got " + quote(*s) + "; allowed: " + what);
  return *s;
}

std::string TomlReader::choice(std::string_view key, const std::vector<std::string>& allowed) const {
  if (!has(key)) throw InputError(doc_->file, key_path(key), "missing required key; allowed: one of " + join(allowed));
  return choice_or(key, std::string(), allowed);
}

// --- unknown keys -----------------------------------------------------------------------------

namespace {
void walk(const TomlReader::Doc& doc, const toml::table& t, const std::string& path) {
  for (const auto& [k, node] : t) {
    const std::string key(k.str());
    const std::string full = path.empty() ? key : path + "." + key;
    if (!doc.asked_full.count(full)) {
      const auto it = doc.asked.find(path);
      const std::string where = path.empty() ? "at top level" : "in [" + path + "]";
      throw InputError(doc.file, full,
                       "unknown key; allowed " + where + ": " +
                           join(it == doc.asked.end() ? std::vector<std::string>{} : it->second));
    }
    if (const toml::table* sub = node.as_table()) {
      if (doc.entered.count(full)) walk(doc, *sub, full);
    } else if (const toml::array* a = node.as_array()) {
      // Arrays of tables that were read element by element; plain arrays are leaves.
      for (std::size_t i = 0; i < a->size(); ++i) {
        const std::string elem = full + "[" + std::to_string(i) + "]";
        if (const toml::table* et = (*a)[i].as_table(); et && doc.entered.count(elem)) walk(doc, *et, elem);
      }
    }
  }
}
}  // namespace

void TomlReader::reject_unknown_keys() const { walk(*doc_, *doc_->tables[table_id_], path_); }

}  // namespace moto::io
