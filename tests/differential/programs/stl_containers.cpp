// STL containers and algorithms, iostreams with numbers.
#include <algorithm>
#include <deque>
#include <iomanip>
#include <iostream>
#include <list>
#include <map>
#include <numeric>
#include <set>
#include <sstream>
#include <string>
#include <unordered_map>
#include <vector>

int main() {
  std::vector<int> v(20000);
  uint32_t rng = 7;
  for (auto& x : v) x = static_cast<int>((rng = rng * 1664525u + 1013904223u) >> 12) % 100000;
  std::vector<int> sorted = v;
  std::sort(sorted.begin(), sorted.end());
  std::stable_sort(v.begin(), v.end(), [](int a, int b) { return a % 100 < b % 100; });
  std::cout << "sorted " << sorted.front() << ' ' << sorted[10000] << ' ' << sorted.back() << '\n';
  std::cout << "stable " << v[0] << ' ' << v[19999] << '\n';
  std::cout << "sum " << std::accumulate(v.begin(), v.end(), 0LL) << '\n';
  auto [mn, mx] = std::minmax_element(v.begin(), v.end());
  std::cout << "minmax " << *mn << ' ' << *mx << " unique "
            << std::distance(sorted.begin(), std::unique(sorted.begin(), sorted.end())) << '\n';
  std::map<std::string, int> words;
  std::unordered_map<int, std::string> names;
  std::set<double> reals;
  std::deque<int> dq;
  std::list<int> lst;
  for (int i = 0; i < 3000; ++i) {
    std::ostringstream key;
    key << "k" << (i * 37) % 1000;
    words[key.str()] += i;
    names[i % 777] = key.str();
    reals.insert(i / 7.0);
    if (i % 2)
      dq.push_front(i);
    else
      dq.push_back(i);
    lst.push_back(i % 13);
  }
  lst.sort();
  lst.unique();
  std::cout << "map " << words.size() << ' ' << words.begin()->first << '=' << words.begin()->second
            << ' ' << words.rbegin()->first << '\n';
  std::cout << "unordered " << names.size() << ' ' << names[5] << ' ' << names.count(800) << '\n';
  std::cout << "set " << reals.size() << ' ' << std::setprecision(10) << *reals.lower_bound(100.0)
            << '\n';
  std::cout << "deque " << dq.front() << ' ' << dq.back() << ' ' << dq[1500] << " list "
            << lst.size() << '\n';
  std::string s = "The RAD750 flies on Mars";
  std::reverse(s.begin(), s.end());
  std::transform(s.begin(), s.end(), s.begin(), [](char c) { return c == ' ' ? '_' : c; });
  std::cout << s << ' ' << s.find("057") << ' ' << std::fixed << std::setprecision(3) << 2.0 / 3.0
            << ' ' << std::scientific << 12345.678 << '\n';
  std::vector<double> dv(100);
  std::iota(dv.begin(), dv.end(), 0.5);
  std::nth_element(dv.begin(), dv.begin() + 50, dv.end(), std::greater<double>());
  std::cout << std::defaultfloat << "nth " << dv[50] << " inner "
            << std::inner_product(dv.begin(), dv.end(), dv.begin(), 0.0) << '\n';
  return 0;
}
