#include "ground/ops/strict_yaml.hpp"

#include <sys/stat.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>

namespace rp::ground {

void YamlFile::fail(const YAML::Node& at, const std::string& key, const std::string& what) const {
  const int line = at.Mark().line >= 0 ? at.Mark().line + 1 : 0;
  throw ScenarioError(file_ + ":" + std::to_string(line) + ": key '" + key + "': " + what);
}

YAML::Node YamlFile::load() const {
  // A directory opens as a stream and then fails inside the parser with a library message
  // ("basic_filebuf::underflow"): refuse anything but a regular file first.
  struct stat st {};
  if (stat(file_.c_str(), &st) != 0) throw ScenarioError(file_ + ": no such file");
  if (!S_ISREG(st.st_mode)) throw ScenarioError(file_ + ": not a regular file (a directory?)");
  if (!std::ifstream(file_)) throw ScenarioError(file_ + ": cannot read the file");
  try {
    return YAML::LoadFile(file_);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(file_ + ":" + std::to_string(e.mark.line + 1) +
                        ": malformed YAML: " + e.msg);
  }
}

void walk(const YamlFile& c, const YAML::Node& map, const std::string& where, const Handlers& h,
          const std::set<std::string>& required) {
  if (!map.IsMap()) c.fail(map, where, "expected a mapping");
  std::set<std::string> seen;
  for (const auto& kv : map) {
    if (!kv.first.IsScalar()) c.fail(kv.first, where, "a key must be a plain word");
    const std::string key = kv.first.Scalar();
    const auto it = h.find(key);
    if (it == h.end()) c.fail(kv.first, where.empty() ? key : where + "." + key, "unknown key");
    if (!seen.insert(key).second) c.fail(kv.first, key, "given twice");
    it->second(kv.second);
  }
  for (const auto& r : required)
    if (!seen.count(r)) c.fail(map, where.empty() ? r : where + "." + r, "required key missing");
}

double number(const YamlFile& c, const YAML::Node& n, const std::string& key, double lo,
              double hi) {
  double v = 0;
  if (!n.IsScalar() || !YAML::convert<double>::decode(n, v) || !std::isfinite(v))
    c.fail(n, key,
           "'" + (n.IsScalar() ? n.Scalar() : std::string("<not a scalar>")) + "' is not a number");
  if (v < lo || v > hi)
    c.fail(n, key, plain(v) + " is outside [" + plain(lo) + ", " + plain(hi) + "]");
  return v;
}

double whole_number(const YamlFile& c, const YAML::Node& n, const std::string& key, double lo,
                    double hi) {
  const double v = number(c, n, key, lo, hi);
  if (v != std::floor(v)) c.fail(n, key, plain(v) + " is not a whole number");
  return v;
}

void check_file_name(const YamlFile& c, const YAML::Node& at, const std::string& key,
                     const std::string& name) {
  bool ok = !name.empty() && name.size() <= 100 && name[0] != '.';
  for (char ch : name)
    ok =
        ok && (std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-' || ch == '.');
  if (!ok)
    c.fail(at, key,
           "names become file names: 1 to 100 letters, digits, '_', '-' or '.', not starting "
           "with '.'");
}


std::string text(const YamlFile& c, const YAML::Node& n, const std::string& key,
                 const std::set<std::string>& allowed) {
  if (!n.IsScalar()) c.fail(n, key, "expected a string");
  const std::string s = n.Scalar();
  if (!allowed.empty() && !allowed.count(s)) {
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
    c.fail(n, key, "'" + s + "' is not one of " + list);
  }
  return s;
}

bool boolean(const YamlFile& c, const YAML::Node& n, const std::string& key) {
  bool b = false;
  if (!n.IsScalar() || !YAML::convert<bool>::decode(n, b)) c.fail(n, key, "expected true or false");
  return b;
}

}  // namespace rp::ground
