// The timing table against FACTS.md section 6, copied here independently, and the cache's
// pseudo-LRU replacement.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "emulator/isa/fp_bits.hpp"
#include "emulator/isa/semantics.hpp"
#include "emulator/timing/cache.hpp"
#include "emulator/timing/latency_table.hpp"
#include "emulator/timing/profile.hpp"

namespace {

using rp::emu::Insn;
using rp::emu::timing::timing_of;
using rp::emu::timing::Unit;

struct Expected {
  Insn id;
  Unit unit;
  int latency;
  int repeat;
};

// FACTS.md section 6 (latency table and unit list).
const Expected kFacts[] = {
    {Insn::add, Unit::AnyIU, 1, 1},    {Insn::rlwinm, Unit::AnyIU, 1, 1},
    {Insn::cmp, Unit::AnyIU, 1, 1},    {Insn::mulli, Unit::IU1, 3, 1},
    {Insn::divw, Unit::IU1, 19, 19},   {Insn::divwu, Unit::IU1, 19, 19},
    {Insn::lwz, Unit::LSU, 2, 1},      {Insn::lfd, Unit::LSU, 2, 1},
    {Insn::lwbrx, Unit::LSU, 2, 1},    {Insn::lwarx, Unit::LSU, 3, 1},
    {Insn::stwcx_rc, Unit::LSU, 8, 8}, {Insn::fadds, Unit::FPU, 3, 1},
    {Insn::fmuls, Unit::FPU, 3, 1},    {Insn::fmadds, Unit::FPU, 3, 1},
    {Insn::frsp, Unit::FPU, 3, 1},     {Insn::fctiwz, Unit::FPU, 3, 1},
    {Insn::fabs, Unit::FPU, 3, 1},     {Insn::fmul, Unit::FPU, 4, 2},
    {Insn::fmadd, Unit::FPU, 4, 2},    {Insn::fnmsub, Unit::FPU, 4, 2},
    {Insn::fdivs, Unit::FPU, 17, 17},  {Insn::fdiv, Unit::FPU, 31, 31},
    {Insn::mfspr, Unit::SRU, 3, 1},    {Insn::mtspr, Unit::SRU, 2, 1},
    {Insn::crxor, Unit::SRU, 1, 1},    {Insn::bc, Unit::BPU, 1, 1},
};

TEST(TimingTable, MatchesFactsSection6) {
  for (const Expected& e : kFacts) {
    const auto& t = timing_of(e.id);
    EXPECT_EQ(t.unit, e.unit) << rp::emu::mnemonic(e.id);
    EXPECT_EQ(t.latency, e.latency) << rp::emu::mnemonic(e.id);
    EXPECT_EQ(t.repeat, e.repeat) << rp::emu::mnemonic(e.id);
  }
  // mul/div only on IU1 (FACTS: "IU2 integer but not mul/div").
  EXPECT_EQ(timing_of(Insn::mullw).unit, Unit::IU1);
  EXPECT_EQ(timing_of(Insn::mulhwu).unit, Unit::IU1);
}

TEST(TimingTable, IsTotal) {
  for (int i = 0; i < rp::emu::kInsnCount; ++i) {
    EXPECT_GT(timing_of(static_cast<Insn>(i)).latency, 0)
        << rp::emu::mnemonic(static_cast<Insn>(i));
  }
}

// Block schedules (docs/timing-model.md) treat every time at or before a drained entry cycle as
// equal, which holds because a unit is free by the time its instruction's result is ready. A row
// that breaks this silently turns the schedules off (TimingModel's constructor checks it).
TEST(TimingTable, UnitsAreFreeWhenResultsAreReady) {
  for (int i = 0; i < rp::emu::kInsnCount; ++i) {
    const auto& t = timing_of(static_cast<Insn>(i));
    EXPECT_LE(t.repeat, t.latency) << rp::emu::mnemonic(static_cast<Insn>(i));
  }
}

// A timed threaded run executes a load or store without the run loop's D-cache check only when
// its threaded form checks the D-cache's MRU line itself (isa/semantics.cpp): every instruction
// the timing table times as a single load or store must have such a form.
TEST(TimingTable, TimedAccessesAreFilteredInThreadedRuns) {
  using rp::emu::timing::Behaviour;
  int accesses = 0;
  for (int i = 0; i < rp::emu::kInsnCount; ++i) {
    const Insn id = static_cast<Insn>(i);
    const Behaviour b = timing_of(id).behaviour;
    if (b == Behaviour::Load || b == Behaviour::LoadUpdate || b == Behaviour::Store ||
        b == Behaviour::StoreUpdate) {
      ++accesses;
      EXPECT_TRUE(rp::emu::filters_access(id)) << rp::emu::mnemonic(id);
    }
  }
  EXPECT_GT(accesses, 40);  // the table has its loads and stores
}

TEST(Cache, AccessIfHitIsAHitOrNothing) {
  rp::emu::timing::Cache c({32 * 1024, 8, 32});
  EXPECT_FALSE(c.access_if_hit(5, false));
  EXPECT_FALSE(c.access(5, false).hit);  // the probe did not allocate the line
  c.access(5 + 128, false);              // same set: line 5 is no longer the MRU line
  EXPECT_FALSE(c.is_mru(5, false));
  EXPECT_TRUE(c.access_if_hit(5, true));  // a store hit: MRU again, and dirty
  EXPECT_TRUE(c.is_mru(5, true));
}

TEST(Cache, EightWayPseudoLruKeepsRecentLines) {
  rp::emu::timing::Cache c({32 * 1024, 8, 32});
  const uint32_t set_stride = 128;  // 128 sets: lines 128 apart share a set
  for (uint32_t i = 0; i < 8; ++i) EXPECT_FALSE(c.access(i * set_stride, false).hit);
  for (uint32_t i = 0; i < 8; ++i) EXPECT_TRUE(c.access(i * set_stride, false).hit);
  c.access(0, false);                                 // line 0 most recent
  EXPECT_FALSE(c.access(8 * set_stride, false).hit);  // evicts someone, never line 0
  EXPECT_TRUE(c.access(0, false).hit);
  // Nine lines cycled through one 8-way set: pseudo-LRU misses every time.
  rp::emu::timing::Cache d({32 * 1024, 8, 32});
  int misses = 0;
  for (int round = 0; round < 10; ++round)
    for (uint32_t i = 0; i < 9; ++i) misses += !d.access(i * set_stride, false).hit;
  EXPECT_GE(misses, 80);
}

TEST(Cache, DirtyLinesAreCastOut) {
  rp::emu::timing::Cache c({32 * 1024, 8, 32});
  for (uint32_t i = 0; i < 8; ++i) c.access(i * 128, true);
  EXPECT_TRUE(c.access(8 * 128, false).castout);
}

TEST(Profiles, AllShippedProfilesLoad) {
  for (const char* name : {"rad750-200", "rad750-133", "ppc750-l2-1m", "rad750-200-shared"}) {
    const auto p = rp::emu::timing::load_profile(name);
    EXPECT_GT(p.clock_hz, 0) << name;
  }
  EXPECT_EQ(rp::emu::timing::load_profile("rad750-200").clock_hz, 200e6);
  EXPECT_EQ(rp::emu::timing::load_profile("rad750-133").clock_hz, 133e6);
  EXPECT_TRUE(rp::emu::timing::load_profile("ppc750-l2-1m").l2_enabled);
  EXPECT_EQ(rp::emu::timing::load_profile("rad750-200").cache_flush_interval_cycles, 0u);
  EXPECT_EQ(rp::emu::timing::load_profile("rad750-200-shared").cache_flush_interval_cycles,
            200000u);
}

TEST(Profiles, UnknownKeyIsAnErrorNamingFileAndKey) {
  const std::string path = testing::TempDir() + "/bad_profile.json";
  std::ofstream(path) << R"({"clock_hz": 1e8, "clock_mhz": 100})";
  try {
    rp::emu::timing::load_profile(path);
    FAIL() << "accepted an unknown key";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("clock_mhz"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("bad_profile.json"), std::string::npos) << e.what();
  }
}

TEST(FpBits, SingleDoubleMovesAreExactAndKeepNaNPayloads) {
  using rp::emu::double_to_single_bits;
  using rp::emu::single_to_double_bits;
  EXPECT_EQ(single_to_double_bits(0x3F800000u), 0x3FF0000000000000ull);  // 1.0f
  EXPECT_EQ(single_to_double_bits(0x00000001u), 0x36A0000000000000ull);  // smallest denormal
  EXPECT_EQ(single_to_double_bits(0x7F800001u), 0x7FF0000020000000ull);  // SNaN stays signalling
  for (uint32_t w : {0x3F800000u, 0x00000001u, 0x807FFFFFu, 0x7F800001u, 0xFF800000u, 0x00400000u})
    EXPECT_EQ(double_to_single_bits(single_to_double_bits(w)), w) << std::hex << w;
}

}  // namespace
