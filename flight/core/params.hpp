#pragma once
// Parameter plumbing shared by every flight subsystem.
//
// Each subsystem owns one plain struct with a default on every member (units in the names or the
// comments) and a `visit(V&)` that lists its fields once. Validation, the recorded-cycle codec,
// the JSON report and the scenario loader all walk that one list, so a field cannot be added to
// one and forgotten in another. No exceptions, no heap: a failed check fills a ParamError.
#include <cstdio>

namespace rp::flight {

struct ParamError {
  bool failed = false;
  char message[192] = {0};
};

// Visitor that checks each field against its [lo, hi] range and records the first violation as
// "SUBSYSTEM.FIELD = VALUE is outside [lo, hi] UNIT".
class RangeValidator {
 public:
  RangeValidator(const char* subsystem, ParamError& error) : subsystem_(subsystem), error_(error) {}

  void operator()(const char* name, double& v, const char* unit, double lo, double hi) {
    if (!error_.failed && !(v >= lo && v <= hi)) {
      std::snprintf(error_.message, sizeof error_.message, "%s.%s = %g is outside [%g, %g] %s",
                    subsystem_, name, v, lo, hi, unit);
      error_.failed = true;
    }
  }
  void operator()(const char* name, int& v, const char* unit, double lo, double hi) {
    double d = v;
    (*this)(name, d, unit, lo, hi);
  }
  void operator()(const char*, bool&) {}
  void list(const char* name, double* values, int& n, int max_n, const char* unit, double lo,
            double hi) {
    if (!error_.failed && (n < 0 || n > max_n)) {
      std::snprintf(error_.message, sizeof error_.message,
                    "%s.%s has %d entries; at most %d allowed", subsystem_, name, n, max_n);
      error_.failed = true;
    }
    for (int i = 0; i < n && !error_.failed; ++i) (*this)(name, values[i], unit, lo, hi);
  }

  // A cross-field rule that a range cannot express.
  void require(bool ok, const char* what) {
    if (!error_.failed && !ok) {
      std::snprintf(error_.message, sizeof error_.message, "%s: %s", subsystem_, what);
      error_.failed = true;
    }
  }

 private:
  const char* subsystem_;
  ParamError& error_;
};

template <class P>
bool validate_params(const char* subsystem, P& p, ParamError& error) {
  RangeValidator v(subsystem, error);
  p.visit(v);
  p.check(v);
  return !error.failed;
}

}  // namespace rp::flight
