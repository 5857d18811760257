// Virtual dispatch: deep hierarchies, multiple and virtual inheritance, dynamic_cast, typeid,
// pure virtual calls through base pointers, function pointers and std::function.
#include <cstdio>
#include <functional>
#include <memory>
#include <typeinfo>
#include <vector>

struct Shape {
  virtual ~Shape() = default;
  virtual double area() const = 0;
  virtual const char* name() const { return "shape"; }
};
struct Rect : Shape {
  double w, h;
  Rect(double a, double b) : w(a), h(b) {}
  double area() const override { return w * h; }
  const char* name() const override { return "rect"; }
};
struct Square final : Rect {
  explicit Square(double s) : Rect(s, s) {}
  const char* name() const override { return "square"; }
};
struct Circle : Shape {
  double r;
  explicit Circle(double x) : r(x) {}
  double area() const override { return 3.14159265358979 * r * r; }
};
struct Named {
  virtual ~Named() = default;
  virtual int tag() const { return 1; }
};
struct Both : Circle, Named {
  Both() : Circle(0.5) {}
  int tag() const override { return 2; }
  const char* name() const override { return "both"; }
};
struct VBase {
  int v = 10;
  virtual int get() const { return v; }
  virtual ~VBase() = default;
};
struct VLeft : virtual VBase {
  int get() const override { return v + 1; }
};
struct VRight : virtual VBase {};
struct Diamond : VLeft, VRight {};

int main() {
  std::vector<std::unique_ptr<Shape>> shapes;
  for (int i = 0; i < 12; ++i) {
    switch (i % 4) {
      case 0:
        shapes.push_back(std::make_unique<Rect>(i, i + 1));
        break;
      case 1:
        shapes.push_back(std::make_unique<Square>(i));
        break;
      case 2:
        shapes.push_back(std::make_unique<Circle>(i * 0.5));
        break;
      default:
        shapes.push_back(std::make_unique<Both>());
        break;
    }
  }
  double total = 0;
  for (const auto& s : shapes) {
    total += s->area();
    const Named* n = dynamic_cast<const Named*>(s.get());
    std::printf("%-7s %10.4f rect?%d named-tag %d\n", s->name(), s->area(),
                dynamic_cast<const Rect*>(s.get()) != nullptr, n ? n->tag() : 0);
  }
  std::printf("total %.6f typeid %s\n", total, typeid(*shapes[1]).name());
  Diamond d;
  VBase* vb = &d;
  std::printf("diamond %d\n", vb->get());
  std::vector<std::function<int(int)>> fs = {[](int x) { return x * 2; },
                                             [k = 5](int x) { return x + k; }, std::negate<int>()};
  int acc = 1;
  for (int round = 0; round < 10; ++round)
    for (auto& f : fs) acc = f(acc) % 100003;
  std::printf("functions %d\n", acc);
  return 0;
}
