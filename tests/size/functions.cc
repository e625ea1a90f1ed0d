// Fixture of the size_limits_catches_long_function test (tests/CMakeLists.txt):
// scripts/check_size.py must report exactly one violation here, TooLong (81
// lines, the limit being 80), and nothing else: AtLimit::AtLimit is 80 lines,
// and the long namespace, table, class and the lambdas, literals and comments
// holding braces must not be taken for functions or shift a body's end.
// It compiles (g++ -std=c++17 -c), so clang-tidy's readability-function-size
// can be compared on it: it counts the same lengths.
#include <functional>
#include <numeric>
#include <string>
#include <vector>

#define FIXTURE_OPEN {  // a brace in a macro is not code
#if 0
void NotCompiled() {
#endif

extern "C" int FixtureCFunction(int x) { return x + 1; }

namespace fixture {
namespace {

// A brace-initialised global longer than the limit: not a function.
const std::vector<int> kTable = {
    1,
    2,
    3,
    4,
    5,
    6,
    7,
    8,
    9,
    10,
    11,
    12,
    13,
    14,
    15,
    16,
    17,
    18,
    19,
    20,
    21,
    22,
    23,
    24,
    25,
    26,
    27,
    28,
    29,
    30,
    31,
    32,
    33,
    34,
    35,
    36,
    37,
    38,
    39,
    40,
    41,
    42,
    43,
    44,
    45,
    46,
    47,
    48,
    49,
    50,
    51,
    52,
    53,
    54,
    55,
    56,
    57,
    58,
    59,
    60,
    61,
    62,
    63,
    64,
    65,
    66,
    67,
    68,
    69,
    70,
    71,
    72,
    73,
    74,
    75,
    76,
    77,
    78,
    79,
    80,
    81,
    82,
    83,
    84,
    85,
    86,
    87,
    88,
    89,
    90,
};

struct Point {
  int x;
  int y;
};
// Brace-initialised with {}: not a function either.
Point kOrigin{
    0,
    0,
};

}  // namespace

// A class body longer than the limit, with short inline member functions.
class Counter {
 public:
  Counter() : count_{0}, step_(1) {}
  explicit Counter(int step) noexcept : count_{}, step_{step} {}
  int Next() {
    count_ += step_;
    return count_;
  }
  int operator()(int times) const { return times * step_; }
  bool operator==(const Counter& o) const noexcept { return count_ == o.count_; }
  auto Step() const -> int { return step_; }

 private:
  int unused1_ = 1;
  int unused2_ = 2;
  int unused3_ = 3;
  int unused4_ = 4;
  int unused5_ = 5;
  int unused6_ = 6;
  int unused7_ = 7;
  int unused8_ = 8;
  int unused9_ = 9;
  int unused10_ = 10;
  int unused11_ = 11;
  int unused12_ = 12;
  int unused13_ = 13;
  int unused14_ = 14;
  int unused15_ = 15;
  int unused16_ = 16;
  int unused17_ = 17;
  int unused18_ = 18;
  int unused19_ = 19;
  int unused20_ = 20;
  int unused21_ = 21;
  int unused22_ = 22;
  int unused23_ = 23;
  int unused24_ = 24;
  int unused25_ = 25;
  int unused26_ = 26;
  int unused27_ = 27;
  int unused28_ = 28;
  int unused29_ = 29;
  int unused30_ = 30;
  int unused31_ = 31;
  int unused32_ = 32;
  int unused33_ = 33;
  int unused34_ = 34;
  int unused35_ = 35;
  int unused36_ = 36;
  int unused37_ = 37;
  int unused38_ = 38;
  int unused39_ = 39;
  int unused40_ = 40;
  int unused41_ = 41;
  int unused42_ = 42;
  int unused43_ = 43;
  int unused44_ = 44;
  int unused45_ = 45;
  int unused46_ = 46;
  int unused47_ = 47;
  int unused48_ = 48;
  int unused49_ = 49;
  int unused50_ = 50;
  int unused51_ = 51;
  int unused52_ = 52;
  int unused53_ = 53;
  int unused54_ = 54;
  int unused55_ = 55;
  int unused56_ = 56;
  int unused57_ = 57;
  int unused58_ = 58;
  int unused59_ = 59;
  int unused60_ = 60;
  int unused61_ = 61;
  int unused62_ = 62;
  int unused63_ = 63;
  int unused64_ = 64;
  int unused65_ = 65;
  int unused66_ = 66;
  int unused67_ = 67;
  int unused68_ = 68;
  int unused69_ = 69;
  int unused70_ = 70;
  int unused71_ = 71;
  int unused72_ = 72;
  int unused73_ = 73;
  int unused74_ = 74;
  int unused75_ = 75;
  int unused76_ = 76;
  int unused77_ = 77;
  int unused78_ = 78;
  int unused79_ = 79;
  int unused80_ = 80;
  int unused81_ = 81;
  int unused82_ = 82;
  int unused83_ = 83;
  int unused84_ = 84;
  int unused85_ = 85;
  int count_;
  int step_;
};

// 80 lines exactly (the closing brace's line minus the opening brace's):
// within the limit. A constructor with a brace initializer in its list.
class AtLimit {
 public:
  AtLimit();

 private:
  int a_;
  std::string b_;
};

AtLimit::AtLimit() : a_{1}, b_("{") {
  a_ += 1;
  a_ += 2;
  a_ += 3;
  a_ += 4;
  a_ += 5;
  a_ += 6;
  a_ += 7;
  a_ += 8;
  a_ += 9;
  a_ += 10;
  a_ += 11;
  a_ += 12;
  a_ += 13;
  a_ += 14;
  a_ += 15;
  a_ += 16;
  a_ += 17;
  a_ += 18;
  a_ += 19;
  a_ += 20;
  a_ += 21;
  a_ += 22;
  a_ += 23;
  a_ += 24;
  a_ += 25;
  a_ += 26;
  a_ += 27;
  a_ += 28;
  a_ += 29;
  a_ += 30;
  a_ += 31;
  a_ += 32;
  a_ += 33;
  a_ += 34;
  a_ += 35;
  a_ += 36;
  a_ += 37;
  a_ += 38;
  a_ += 39;
  a_ += 40;
  a_ += 41;
  a_ += 42;
  a_ += 43;
  a_ += 44;
  a_ += 45;
  a_ += 46;
  a_ += 47;
  a_ += 48;
  a_ += 49;
  a_ += 50;
  a_ += 51;
  a_ += 52;
  a_ += 53;
  a_ += 54;
  a_ += 55;
  a_ += 56;
  a_ += 57;
  a_ += 58;
  a_ += 59;
  a_ += 60;
  a_ += 61;
  a_ += 62;
  a_ += 63;
  a_ += 64;
  a_ += 65;
  a_ += 66;
  a_ += 67;
  a_ += 68;
  a_ += 69;
  a_ += 70;
  a_ += 71;
  a_ += 72;
  a_ += 73;
  a_ += 74;
  a_ += 75;
  a_ += 76;
  a_ += 77;
  a_ += 78;
  a_ += 79;
}

// Lambdas, a local class, and braces in literals and comments, within the limit.
template <typename T>
auto Lambdas(const std::vector<T>& v) -> T {
  const char open = '{';
  const char close = '}';  // }
  const std::string s = "{ \" {";
  const std::string raw = R"x(a "}" {)x";
  /* { */
  T total{};
  auto add = [&total](T x) {
    total += x;
  };
  for (const T& x : v) {
    add(x);
  }
  struct Local {
    int Twice(int x) { return 2 * x; }
  };
  auto twice = [](int x) { return Local{}.Twice(x); };
  std::function<int(int)> f = [twice](int x) -> int {
    if constexpr (sizeof(T) > 1) {
      return twice(x);
    } else {
      return x;
    }
  };
  const int n = 1'000'000;
  return total + static_cast<T>(f(open) + close + s.size() + raw.size() + n * 0);
}

}  // namespace fixture

// 81 lines: over the limit, the one violation.
int TooLong(int x) {
  x += 1;
  x += 2;
  x += 3;
  x += 4;
  x += 5;
  x += 6;
  x += 7;
  x += 8;
  x += 9;
  x += 10;
  x += 11;
  x += 12;
  x += 13;
  x += 14;
  x += 15;
  x += 16;
  x += 17;
  x += 18;
  x += 19;
  x += 20;
  x += 21;
  x += 22;
  x += 23;
  x += 24;
  x += 25;
  x += 26;
  x += 27;
  x += 28;
  x += 29;
  x += 30;
  x += 31;
  x += 32;
  x += 33;
  x += 34;
  x += 35;
  x += 36;
  x += 37;
  x += 38;
  x += 39;
  x += 40;
  x += 41;
  x += 42;
  x += 43;
  x += 44;
  x += 45;
  x += 46;
  x += 47;
  x += 48;
  x += 49;
  x += 50;
  x += 51;
  x += 52;
  x += 53;
  x += 54;
  x += 55;
  x += 56;
  x += 57;
  x += 58;
  x += 59;
  x += 60;
  x += 61;
  x += 62;
  x += 63;
  x += 64;
  x += 65;
  x += 66;
  x += 67;
  x += 68;
  x += 69;
  x += 70;
  x += 71;
  x += 72;
  x += 73;
  x += 74;
  x += 75;
  x += 76;
  x += 77;
  x += 78;
  x += 79;
  return x;
}

int UseAll() {
  return fixture::Lambdas(std::vector<int>{1, 2}) + TooLong(0) + FixtureCFunction(0) + fixture::kOrigin.x;
}
