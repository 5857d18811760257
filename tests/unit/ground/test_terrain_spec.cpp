// SPEC parsing: every good form, and every bad form with a message naming the spec and the part.
#include <gtest/gtest.h>

#include <cctype>
#include <ostream>
#include <string>

#include "ground/terrain/terrain.hpp"

using rp::ground::parse_terrain_spec;
using rp::ground::TerrainClass;
using rp::ground::TerrainSpec;
using rp::ground::TerrainSpecError;
using K = TerrainSpec::Kind;

TEST(TerrainSpec, Flat) {
  EXPECT_EQ(parse_terrain_spec("flat").kind, K::kFlat);
}

TEST(TerrainSpec, Plane) {
  const TerrainSpec s = parse_terrain_spec("plane:12.5");
  EXPECT_EQ(s.kind, K::kPlane);
  EXPECT_DOUBLE_EQ(s.plane.slope_deg, 12.5);
  EXPECT_DOUBLE_EQ(s.plane.aspect_deg, 0.0);
  EXPECT_DOUBLE_EQ(parse_terrain_spec("plane:5,aspect=-90").plane.aspect_deg, -90.0);
}

TEST(TerrainSpec, Step) {
  const TerrainSpec s = parse_terrain_spec("step:0.25@1.5");
  EXPECT_EQ(s.kind, K::kStep);
  EXPECT_DOUBLE_EQ(s.step.height_m, 0.25);
  EXPECT_DOUBLE_EQ(s.step.x_m, 1.5);
  EXPECT_DOUBLE_EQ(parse_terrain_spec("step:-0.1@-2").step.height_m, -0.1);
}

TEST(TerrainSpec, Rock) {
  const TerrainSpec s = parse_terrain_spec("rock:0.6@3,-1");
  EXPECT_EQ(s.kind, K::kRock);
  EXPECT_DOUBLE_EQ(s.rock.diameter_m, 0.6);
  EXPECT_DOUBLE_EQ(s.rock.x_m, 3.0);
  EXPECT_DOUBLE_EQ(s.rock.y_m, -1.0);
  EXPECT_DOUBLE_EQ(s.rock.height_m, 0.3);  // 0.5 D by default
  EXPECT_DOUBLE_EQ(parse_terrain_spec("rock:0.6@3,-1,height=0.2").rock.height_m, 0.2);
}

TEST(TerrainSpec, RandomRequiredAndOptionalKeys) {
  const TerrainSpec s = parse_terrain_spec("random:cfa=0.1,slope=5,seed=42");
  EXPECT_EQ(s.kind, K::kRandom);
  EXPECT_DOUBLE_EQ(s.random.cfa, 0.1);
  EXPECT_DOUBLE_EQ(s.random.slope_deg, 5.0);
  EXPECT_EQ(s.random.seed, 42u);
  const TerrainSpec all = parse_terrain_spec(
      "random:seed=7,slope=20,cfa=0.2,aspect=45,rough=0.01,dmin=0.2,dmax=1.5,bury=0.3,hratio=0.4,"
      "clear=3");
  EXPECT_DOUBLE_EQ(all.random.aspect_deg, 45.0);
  EXPECT_DOUBLE_EQ(all.random.rough_rms_m, 0.01);
  EXPECT_DOUBLE_EQ(all.random.d_min_m, 0.2);
  EXPECT_DOUBLE_EQ(all.random.d_max_m, 1.5);
  EXPECT_DOUBLE_EQ(all.random.bury_min, 0.3);
  EXPECT_DOUBLE_EQ(all.random.bury_max, 0.3);
  EXPECT_DOUBLE_EQ(all.random.height_ratio_min, 0.4);
  EXPECT_DOUBLE_EQ(all.random.height_ratio_max, 0.4);
  const TerrainSpec spread =
      parse_terrain_spec("random:seed=7,slope=2,cfa=0.1,hratio=0.25-0.5,bury=0-0.3");
  EXPECT_DOUBLE_EQ(spread.random.height_ratio_min, 0.25);
  EXPECT_DOUBLE_EQ(spread.random.height_ratio_max, 0.5);
  EXPECT_DOUBLE_EQ(spread.random.bury_min, 0.0);
  EXPECT_DOUBLE_EQ(spread.random.bury_max, 0.3);
  EXPECT_THROW(parse_terrain_spec("random:seed=7,slope=2,cfa=0.1,hratio=0.5-0.25"),
               TerrainSpecError);
  EXPECT_DOUBLE_EQ(all.random.clear_radius_m, 3.0);
}

TEST(TerrainSpec, Dem) {
  const TerrainSpec s = parse_terrain_spec("dem:/data/jezero.tif");
  EXPECT_EQ(s.kind, K::kDem);
  EXPECT_EQ(s.dem_path, "/data/jezero.tif");
}

TEST(TerrainSpec, Classes) {
  EXPECT_EQ(parse_terrain_spec("random:cfa=0.07,slope=15,seed=1").terrain_class(),
            TerrainClass::kBenign);
  EXPECT_EQ(parse_terrain_spec("random:cfa=0.08,slope=0,seed=1").terrain_class(),
            TerrainClass::kComplex);
  EXPECT_EQ(parse_terrain_spec("random:cfa=0.05,slope=16,seed=1").terrain_class(),
            TerrainClass::kComplex);
  EXPECT_EQ(parse_terrain_spec("plane:20").terrain_class(), TerrainClass::kComplex);
  EXPECT_EQ(parse_terrain_spec("flat").terrain_class(), TerrainClass::kBenign);
}

struct BadSpec {
  const char* spec;
  const char* expected;  // must appear in what() besides the quoted spec
};

// gtest prints parameters into test names; print the spec, not the struct's bytes.
void PrintTo(const BadSpec& b, std::ostream* os) {
  *os << "'" << b.spec << "'";
}

class TerrainSpecBad : public ::testing::TestWithParam<BadSpec> {};

TEST_P(TerrainSpecBad, ThrowsNamingSpecAndPart) {
  const BadSpec& b = GetParam();
  try {
    parse_terrain_spec(b.spec);
    FAIL() << "no error for '" << b.spec << "'";
  } catch (const TerrainSpecError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(std::string("terrain spec '") + b.spec + "'"), std::string::npos) << what;
    EXPECT_NE(what.find(b.expected), std::string::npos) << what;
  }
}

INSTANTIATE_TEST_SUITE_P(
    AllForms, TerrainSpecBad,
    ::testing::Values(
        BadSpec{"", "empty"}, BadSpec{"hill:3", "unknown kind 'hill'"},
        BadSpec{"flat:1", "flat takes no parameters"},
        BadSpec{"plane:abc", "SLOPE_DEG 'abc' is not a number"},
        BadSpec{"plane:", "needs parameters"},
        BadSpec{"plane:60", "SLOPE_DEG 60 is out of range [0, 60)"},
        BadSpec{"plane:-5", "SLOPE_DEG -5 is out of range"},
        BadSpec{"plane:nan", "SLOPE_DEG 'nan' is not a number"},
        BadSpec{"plane:10,azimuth=3", "unknown key 'azimuth'"},
        BadSpec{"plane:10,aspect=x", "aspect 'x' is not a number"},
        BadSpec{"plane:10,,aspect=3", "empty item"},
        BadSpec{"step:0.2", "expected step:HEIGHT_M@X_M"},
        BadSpec{"step:0.2@", "expected step:HEIGHT_M@X_M"},
        BadSpec{"step:h@1", "HEIGHT_M 'h' is not a number"},
        BadSpec{"step:0.2@1m", "X_M '1m' is not a number"},
        BadSpec{"rock:-0.5@1,2", "DIAMETER_M -0.5 is out of range (0, 20]"},
        BadSpec{"rock:0@1,2", "DIAMETER_M 0 is out of range"},
        BadSpec{"rock:0.5@1", "expected rock:DIAMETER_M@X,Y"},
        BadSpec{"rock:0.5@1,y", "Y 'y' is not a number"},
        BadSpec{"rock:0.5@1,2,height=-1", "height -1 is out of range"},
        BadSpec{"rock:0.5@1,2,size=1", "unknown key 'size'"},
        BadSpec{"random:cfa=0.1,slope=5", "missing seed="},
        BadSpec{"random:slope=5,seed=1", "missing cfa="},
        BadSpec{"random:cfa=0,slope=5,seed=1", "cfa 0 is out of range (0, 0.5]"},
        BadSpec{"random:cfa=0.6,slope=5,seed=1", "cfa 0.6 is out of range"},
        BadSpec{"random:cfa=0.1,slope=60,seed=1", "slope 60 is out of range [0, 60)"},
        BadSpec{"random:cfa=0.1,slope=5,seed=-1", "seed '-1' is not a non-negative integer"},
        BadSpec{"random:cfa=0.1,slope=5,seed=1.5", "seed '1.5'"},
        BadSpec{"random:cfa=0.1,slope=5,seed=1,cfa=0.2", "key 'cfa' given twice"},
        BadSpec{"random:cfa=0.1,slope=5,seed=1,rocks=3", "unknown key 'rocks'"},
        BadSpec{"random:cfa=0.1,slope=5,seed", "'seed' is not KEY=VALUE"},
        BadSpec{"random:cfa=0.1,slope=5,seed=1,dmin=1,dmax=0.5", "dmax 0.5 must exceed dmin 1"},
        BadSpec{"random:cfa=0.1,slope=5,seed=1,dmin=-1", "dmin -1 is out of range"},
        BadSpec{"random:cfa=0.1,slope=5,seed=1,bury=1", "bury 1 is out of range"},
        BadSpec{"random:cfa=0.1,slope=5,seed=1,rough=-0.1", "rough -0.1 is out of range"}),
    // Stable, readable test names: the case's index and its spec with punctuation replaced.
    [](const ::testing::TestParamInfo<BadSpec>& info) {
      std::string name = std::to_string(info.index) + "_";
      for (const char* c = info.param.spec; *c; ++c) {
        name += std::isalnum(static_cast<unsigned char>(*c)) ? *c : '_';
      }
      return name;
    });
