// C++ exceptions: unwinding through frames with destructors, rethrow, nested try, standard types.
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

static int live_guards = 0;
struct Guard {
  int id;
  explicit Guard(int i) : id(i) { ++live_guards; }
  ~Guard() {
    --live_guards;
    std::printf("~Guard %d\n", id);
  }
};

struct Custom : std::runtime_error {
  int code;
  Custom(const std::string& w, int c) : std::runtime_error(w), code(c) {}
};

static int thrower(int depth, int kind) {
  Guard g(depth);
  if (depth == 0) {
    switch (kind) {
      case 0:
        throw std::out_of_range("index 7");
      case 1:
        throw Custom("custom failure", 42);
      case 2:
        throw 17;
      case 3:
        throw std::string("a string");
      default:
        return std::vector<int>(3).at(5);
    }
  }
  return thrower(depth - 1, kind) + 1;
}

int main() {
  for (int kind = 0; kind < 5; ++kind) {
    try {
      try {
        thrower(3, kind);
      } catch (const std::logic_error& e) {
        std::printf("inner logic_error: %s\n", e.what());
        throw;
      }
    } catch (const Custom& e) {
      std::printf("Custom %s %d\n", e.what(), e.code);
    } catch (const std::exception& e) {
      std::printf("std::exception %s\n", e.what());
    } catch (int v) {
      std::printf("int %d\n", v);
    } catch (...) {
      std::printf("something else\n");
    }
    std::printf("guards alive %d\n", live_guards);
  }
  try {
    auto p = std::make_unique<Guard>(99);
    throw std::bad_alloc();
  } catch (const std::bad_alloc& e) {
    std::printf("bad_alloc: %s\n", e.what());
  }
  std::exception_ptr ep;
  try {
    throw std::invalid_argument("stored");
  } catch (...) {
    ep = std::current_exception();
  }
  try {
    std::rethrow_exception(ep);
  } catch (const std::invalid_argument& e) {
    std::printf("rethrown %s\n", e.what());
  }
  return 0;
}
