#include "emulator/timing/model.hpp"

#include <emmintrin.h>

#include <cstring>
#include <memory>

namespace rp::emu::timing {

namespace {
constexpr uint32_t kBoIgnoreCr = 0x10, kBoKeepCtr = 0x04;
}  // namespace

// mullw/mulhw(u) exit early on small multipliers (FACTS.md section 6: 2-5 cycles, 2-6 for mulhwu,
// "by operand size [unconfirmed per size]"). Assumption: one cycle per significant byte of RB.
uint32_t TimingModel::multiply_latency(Insn id, uint32_t rb) {
  const bool is_unsigned = id == Insn::mulhwu;
  const int32_t s = static_cast<int32_t>(rb);
  auto fits = [&](int bits) {
    if (is_unsigned) return (rb >> bits) == 0;
    const int32_t lo = -(1 << (bits - 1)), hi = (1 << (bits - 1)) - 1;
    return s >= lo && s <= hi;
  };
  if (fits(8)) return 2;
  if (fits(16)) return 3;
  if (fits(24)) return 4;
  return is_unsigned ? 6 : 5;
}

void TimingModel::note_slow(const DecodedOp& op, const Cpu& c, uint64_t& code) {
  if (op.timing & packed::kCaptureRb) {
    code = code << 3 | (multiply_latency(op.id, c.gpr[op.rb]) - 1);
  } else {
    dcache_.access(op.effective_address(c) >> 5, true);  // dcbz, as adjust() does
  }
}

TimingModel::TimingModel(const TimingProfile& profile)
    : profile_(profile),
      rows_(timing_rows()),
      icache_(profile.l1i),
      dcache_(profile.l1d),
      l2_(profile.l2),
      next_flush_(profile.cache_flush_interval_cycles ? profile.cache_flush_interval_cycles
                                                      : UINT64_MAX) {
  std::memset(bht_, 1, sizeof bht_);  // assumption: counters start weakly not-taken
  for (auto& set : btic_) std::fill(std::begin(set), std::end(set), 1u);
  for (int i = 0; i < kInsnCount; ++i) {
    schedules_exact_ &= rows_[i].latency >= 1 && rows_[i].repeat <= rows_[i].latency;
  }
}

// Blocks with multiple/string moves (whose timing depends on the cache lines they touch) and
// blocks with more than kMaxMultiplies early-exit multiplies have no schedules.
BlockSchedule* TimingModel::new_schedule(Block& b) const {
  auto s = std::make_shared<BlockSchedule>();
  s->eligible = schedules_exact_;
  for (const DecodedOp& op : b.ops) {
    const InsnTiming& row = rows_[static_cast<int>(op.id)];
    // (multiply_latency() is at most 6 cycles)
    const uint32_t longest =
        std::max<uint32_t>(row.latency, row.behaviour == Behaviour::MulByOperandSize ? 6 : 0);
    s->time_span += longest + std::max<uint32_t>(row.repeat, longest) + 2;
    if (!(op.timing & packed::kSlow)) continue;
    const Behaviour how = row.behaviour;
    s->multiplies += how == Behaviour::MulByOperandSize;
    s->eligible &= how == Behaviour::MulByOperandSize || how == Behaviour::CacheLine;
  }
  // The run loop notes a multiply or dcbz before it executes, which for a block's last op is after
  // the replay (a block ends so only when it reaches its length limit).
  s->eligible &= s->multiplies <= kMaxMultiplies && !(b.ops.back().timing & packed::kSlow);
  if (s->eligible) find_live_in(b, *s);
  b.schedule = s;
  return s.get();
}

// What issue() reads of the entry state in b: every other time on the scoreboard is overwritten
// by the block before it is read, or never read in it.
void TimingModel::find_live_in(const Block& b, BlockSchedule& s) {
  bool written[kResourceCount] = {}, read[kQueueTimes] = {};
  int issued = 0;
  for (const DecodedOp& op : b.ops) {
    if (op.timing & packed::kBranch) continue;  // timed by branch(), on the live scoreboard
    for (uint8_t r : op.use.src) {
      if (r != kNoSource && !written[r]) read[r] = true;
    }
    written[op.use.dst[0]] = written[op.use.dst[1]] = true;
    const auto unit = static_cast<Unit>((op.timing >> packed::kUnitShift) & 0xF);
    if (unit == Unit::AnyIU) {
      s.picks_iu = true;
      read[kResourceCount + int(Unit::IU1)] = read[kResourceCount + int(Unit::IU2)] = true;
    } else {
      read[kResourceCount + int(unit)] = true;
    }
    ++issued;
  }
  for (int i = 0; i < kQueueTimes; ++i) {
    if (read[i] && i != kNoDest) s.live_times.push_back(static_cast<uint8_t>(i));
  }
  s.queue_reads = std::min(issued, kCompletionQueue);
  s.key_length = static_cast<int>(s.live_times.size()) + s.queue_reads + 4;
}

// A live-in entry through the block's cache of recent ones: the entry state as a fixed-length
// key (each time after the entry cycle, 0 at or before it; the last completion and how many
// completed in its cycle, 0 when at or before; the slot; 1 + IU2-first when both integer units
// are free and the block picks one, else 0), hashed, compared word by word. A key not cached
// is looked up (or its schedule built) by variant_for_entry().
const ScheduleVariant* TimingModel::live_in_variant(const Block& b, BlockSchedule& s,
                                                    const Dispatch& d) {
  constexpr int kMaxKey = 64;
  if (s.key_length > kMaxKey) return variant_for_entry(b, s, d, true);
  const uint64_t e = d.cycle;
  uint32_t key[kMaxKey];
  auto rel = [e](uint64_t t) { return t > e ? static_cast<uint32_t>(t - e) : 0u; };
  const uint64_t* const times = sb_.times();
  int n = 0;
  for (uint8_t i : s.live_times) key[n++] = rel(times[i]);
  for (int j = 0, q = d.cq_pos; j < s.queue_reads; ++j, q = q == kCompletionQueue - 1 ? 0 : q + 1) {
    key[n++] = rel(sb_.completion_queue[q]);
  }
  const bool pending = d.last_complete > e;
  key[n++] = rel(d.last_complete);
  key[n++] = pending ? d.completed_in_cycle : 0;
  key[n++] = d.slot;
  const uint64_t iu1 = sb_.unit_free[int(Unit::IU1)], iu2 = sb_.unit_free[int(Unit::IU2)];
  key[n++] = s.picks_iu && iu1 <= e && iu2 <= e ? 1 + (iu2 < iu1) : 0;
  uint64_t hash = 0xcbf29ce484222325u;
  for (int i = 0; i < n; ++i) hash = (hash ^ key[i]) * 0x100000001b3u;
  const int slot = static_cast<int>(hash >> 60) & (BlockSchedule::kLiveSlots - 1);
  if (s.live_keys.empty()) s.live_keys.resize(size_t{BlockSchedule::kLiveSlots} * n);
  uint32_t* const cached = s.live_keys.data() + size_t(slot) * n;
  if (s.live_variant[slot] && s.live_hash[slot] == hash && std::equal(key, key + n, cached)) {
    return s.live_variant[slot];
  }
  const ScheduleVariant* v = variant_for_entry(b, s, d, true);
  if (v) {
    s.live_hash[slot] = hash;
    s.live_variant[slot] = v;
    std::copy(key, key + n, cached);
  }
  return v;
}

// schedule_for() when the previous schedule has no link to b in this entry state: a new link
// (the entry state read from the scoreboard), a drained entry, or else a live-in entry: the
// entry state read only where this block reads it (BlockSchedule::live_times). The latter
// times the block just as exactly, but says nothing of the rest of the scoreboard, so the next
// block is not chained to it.
const ScheduleVariant* TimingModel::first_schedule_for(Block& b, const Dispatch& d,
                                                       const ScheduleVariant* previous) {
  BlockSchedule* s = b.schedule.get();
  if (!s) s = new_schedule(b);
  if (!s->eligible) return nullptr;
  chainable_ = true;
  if (previous) {
    const ScheduleVariant* v = variant_for_entry(b, *s, d, false);
    if (v) {
      auto& p = *const_cast<ScheduleVariant*>(previous);
      const uint32_t key = ScheduleVariant::next_key(d.cycle - chain_entry_, d.slot);
      if (key != ~0u) {
        constexpr int n = ScheduleVariant::kNext;
        std::copy_backward(p.next_keys, p.next_keys + n - 1, p.next_keys + n);
        std::copy_backward(p.next_block, p.next_block + n - 1, p.next_block + n);
        std::copy_backward(p.next_variant, p.next_variant + n - 1, p.next_variant + n);
        p.next_keys[0] = key;
        p.next_block[0] = &b;
        p.next_variant[0] = v;
      }
      return v;
    }
  } else if (d.last_complete <= d.cycle && sb_.ready[kLr] <= d.cycle) {
    const int iu2_first = sb_.unit_free[int(Unit::IU2)] < sb_.unit_free[int(Unit::IU1)];
    const ScheduleVariant*& v = s->drained[d.slot * 2 + iu2_first];
    if (!v) v = variant_for_entry(b, *s, d, false);
    if (v) return v;
  }
  chainable_ = false;
  return live_in_variant(b, *s, d);
}

// A live-in entry's replay: op by op, every effect. The write lists leave out writes that only
// a whole entry state shows to be irrelevant (build_schedule()).
void TimingModel::replay_live_in(const ScheduleVariant& v) {
  Dispatch d = dispatch_state();
  replay_prefix(v, v.effects.size(), d);
  set_dispatch_state(d);
}

namespace {
// The keys of a schedule's entry state: a resource's ready time, a unit's free time, the
// completion queue from the next entry to use, the last completion and how many completed in
// its cycle, the dispatch slot, and whether IU2 is free before IU1 when both are free by entry.
enum EntryKey : uint32_t {
  kReady = 0,
  kUnitFree = kReady + kResourceCount,
  kQueue = kUnitFree + kUnitCount,
  kLastComplete = kQueue + TimingModel::kCompletionQueue,
  kCompletedInCycle,
  kSlot,
  kIu2First,
};
}  // namespace

// The entry state of b relative to d.cycle, read from the scoreboard (the whole of it, or with
// live_in_only what the block reads), and the schedule for it (built the first time it is seen;
// null once the block has 64). The keys of both kinds are in the same order, so a live-in entry
// state that equals a whole one is the same schedule.
const ScheduleVariant* TimingModel::variant_for_entry(const Block& b, BlockSchedule& s,
                                                      const Dispatch& d, bool live_in_only) {
  constexpr size_t kMaxVariants = 64;
  if (s.full) return nullptr;
  const uint64_t e = d.cycle;
  std::vector<std::pair<uint32_t, uint32_t>>& entry = entry_scratch_;
  entry.clear();
  auto after_entry = [&](uint32_t key, uint64_t t) {
    if (t > e) entry.emplace_back(key, static_cast<uint32_t>(t - e));
  };
  const uint64_t* const times = sb_.times();
  int queue_reads = kCompletionQueue;
  if (live_in_only) {
    // kReady + r and kUnitFree + u are the times() indices themselves.
    for (uint8_t i : s.live_times) after_entry(i, times[i]);
    queue_reads = s.queue_reads;
  } else {
    for (uint32_t r = 0; r < kNoDest; ++r) after_entry(kReady + r, times[r]);
    for (uint32_t u = 0; u < kUnitCount; ++u) after_entry(kUnitFree + u, times[kUnitFree + u]);
  }
  for (int j = 0; j < queue_reads; ++j) {
    after_entry(kQueue + j, sb_.completion_queue[(d.cq_pos + j) % kCompletionQueue]);
  }
  if (d.last_complete > e) {
    after_entry(kLastComplete, d.last_complete);
    entry.emplace_back(kCompletedInCycle, d.completed_in_cycle);
  }
  entry.emplace_back(kSlot, d.slot);
  const uint64_t iu1 = sb_.unit_free[int(Unit::IU1)], iu2 = sb_.unit_free[int(Unit::IU2)];
  if ((!live_in_only || s.picks_iu) && iu1 <= e && iu2 <= e) {
    entry.emplace_back(kIu2First, iu2 < iu1);
  }
  uint64_t hash = 0;
  for (const auto& [key, value] : entry)
    hash = (hash ^ (uint64_t{key} << 32 | value)) * 0x100000001b3u;
  for (const auto& v : s.variants) {
    if (v->entry_hash == hash && v->entry == entry) return v.get();
  }
  uint32_t latest = 0;
  for (const auto& [key, value] : entry) latest = std::max(latest, value);
  if (uint64_t{latest} + s.time_span > kMaxScheduleTime) return nullptr;  // not in 16 bits
  if (s.variants.size() == kMaxVariants) {
    s.full = true;  // a block timed in this many ways is not worth reading the scoreboard for
    return nullptr;
  }
  auto v = std::make_unique<ScheduleVariant>();
  v->entry = entry;
  v->entry_hash = hash;
  v->multiplies = static_cast<uint8_t>(s.multiplies);
  if (!v->multiplies) build_schedule(b, *v, 0);
  s.variants.push_back(std::move(v));
  return s.variants.back().get();
}

// The schedule of a block with multiplies, for this entry state and these latencies: built the
// first time they are seen (every sequence seen is kept, at most 64 per entry state; beyond
// that the last one is replaced).
const ScheduleVariant& TimingModel::resolve(const ScheduleVariant& v, const Block& b, uint64_t code,
                                            size_t executed) {
  int noted = 0;
  for (size_t i = 0; i < executed; ++i) noted += (b.ops[i].timing & packed::kCaptureRb) != 0;
  for (int i = noted; i < v.multiplies; ++i) code = code << 3 | 1;  // latency 2
  for (const auto& [c, schedule] : v.by_latency) {
    if (c == code) return *schedule;
  }
  auto schedule = std::make_unique<ScheduleVariant>();
  schedule->entry = v.entry;
  schedule->entry_hash = v.entry_hash;
  build_schedule(b, *schedule, code);
  if (v.by_latency.size() == 64) v.by_latency.pop_back();
  v.by_latency.emplace_back(code, std::move(schedule));
  return *v.by_latency.back().second;
}

// issue() itself on a scratch scoreboard holding the entry state: every time left out of it is
// the entry cycle (anything at or before it delays nothing), IU2 one cycle earlier when it is
// the first free integer unit. latencies: those of the block's multiplies (the code of resolve()).
void TimingModel::build_schedule(const Block& b, ScheduleVariant& v, uint64_t latencies) {
  constexpr uint64_t kEntry = 1u << 20;
  Scoreboard sb;
  std::fill(std::begin(sb.ready), std::end(sb.ready), kEntry);
  std::fill(std::begin(sb.unit_free), std::end(sb.unit_free), kEntry);
  std::fill(std::begin(sb.completion_queue), std::end(sb.completion_queue), kEntry);
  Dispatch d{kEntry, 0, kEntry, 0, 0};
  for (const auto& [key, value] : v.entry) {
    if (key < kUnitFree) {
      sb.ready[key - kReady] = kEntry + value;
    } else if (key < kQueue) {
      sb.unit_free[key - kUnitFree] = kEntry + value;
    } else if (key < kLastComplete) {
      sb.completion_queue[key - kQueue] = kEntry + value;
    } else if (key == kLastComplete) {
      d.last_complete = kEntry + value;
    } else if (key == kCompletedInCycle) {
      d.completed_in_cycle = value;
    } else if (key == kSlot) {
      d.slot = value;
    } else if (key == kIu2First && value) {
      sb.unit_free[int(Unit::IU2)] = kEntry - 1;
    }
  }
  const Scoreboard before = sb;  // the entry state, for the writes a chained replay leaves out
  const Cpu unused;              // issue<true> reads no register
  auto rel = [](uint64_t t) { return static_cast<uint32_t>(t - kEntry); };
  auto rel16 = [](uint64_t t) { return static_cast<uint16_t>(t - kEntry); };  // time_span
  bool written[kResourceCount] = {}, used[kUnitCount] = {};
  // The last kCompletionQueue completion times (a ring): only those stay in the queue.
  uint32_t completions[kCompletionQueue] = {};
  size_t n = 0;  // instructions issued
  int multiplies_left = 0;
  for (const DecodedOp& op : b.ops) multiplies_left += (op.timing & packed::kCaptureRb) != 0;
  v.effects.reserve(b.ops.size());
  for (const DecodedOp& op : b.ops) {
    OpEffect e{};
    if (!(op.timing & packed::kBranch)) {
      const int cq = d.cq_pos;
      uint32_t latency = 0;
      if (op.timing & packed::kCaptureRb) {
        latency = static_cast<uint32_t>(latencies >> (3 * --multiplies_left) & 7) + 1;
      }
      const int unit = issue<true>(d, sb, op, unused, latency);
      e = {op.use.dst[0],
           op.use.dst[1],
           static_cast<uint8_t>(unit),
           rel(sb.ready[op.use.dst[0]]),
           rel(sb.ready[op.use.dst[1]]),
           rel(sb.unit_free[unit]),
           rel(sb.completion_queue[cq]),
           rel(d.cycle),
           rel(d.last_complete),
           d.slot,
           d.completed_in_cycle};
      written[op.use.dst[0]] = written[op.use.dst[1]] = used[unit] = true;
      completions[n++ % kCompletionQueue] = e.at;
      v.issues = true;
      v.exit = {e.cycle, e.slot, e.last_complete, e.completed_in_cycle};
      v.effects.push_back(e);
    }
  }
  // The writes a replay from a whole entry state (chained or drained) can leave out: a time at or
  // before the block's last dispatch cycle that replaces another such time. Every later reader
  // compares it with a dispatch cycle at least that late (a max, or branch()'s "ready by
  // dispatch"), or keeps only the times after its entry (entry states), so either value reads
  // the same. The integer units' free times are kept: which of the two is free first tells
  // past times apart. (A live-in entry knows only what the block reads, so its replay writes
  // every op's effects: replay().)
  const uint64_t last_dispatch = d.cycle;
  auto settled = [last_dispatch](uint64_t old_time, uint64_t new_time) {
    return old_time <= last_dispatch && new_time <= last_dispatch;
  };
  ScheduleVariant::Write times[kQueueTimes];
  size_t written_count = 0;
  for (int r = 0; r < kNoDest; ++r) {
    if (written[r] && !settled(before.ready[r], sb.ready[r])) {
      times[written_count++] = {static_cast<uint8_t>(r), rel16(sb.ready[r])};
    }
  }
  for (int u = 0; u < kUnitCount; ++u) {
    const bool integer_unit = u == int(Unit::IU1) || u == int(Unit::IU2);
    if (used[u] && (integer_unit || !settled(before.unit_free[u], sb.unit_free[u]))) {
      times[written_count++] = {static_cast<uint8_t>(kResourceCount + u), rel16(sb.unit_free[u])};
    }
  }
  // The i-th of n completions takes the queue entry (entry position + i) mod 6; of those that
  // share an entry the last stays (scratch entry i mod 6, whose entry-state time is before's).
  size_t queue_kept[kCompletionQueue], kept = 0;
  for (size_t i = n - std::min<size_t>(n, kCompletionQueue); i < n; ++i) {
    const size_t scratch = i % kCompletionQueue;
    if (!settled(before.completion_queue[scratch], kEntry + completions[scratch])) {
      queue_kept[kept++] = i;
    }
  }
  const size_t per_pos = written_count + kept;
  v.writes = std::make_unique<ScheduleVariant::Write[]>(kCompletionQueue * per_pos);
  auto* w = v.writes.get();
  for (int pos = 0; pos < kCompletionQueue; ++pos) {
    v.writes_begin[pos] = static_cast<uint16_t>(pos * per_pos);
    w = std::copy(times, times + written_count, w);
    for (size_t k = 0; k < kept; ++k) {
      const size_t i = queue_kept[k];
      const int entry = static_cast<int>((pos + i) % kCompletionQueue);
      *w++ = {static_cast<uint8_t>(kQueueTimes + entry),
              static_cast<uint16_t>(completions[i % kCompletionQueue])};
    }
    v.cq_pos_after[pos] = static_cast<uint8_t>((pos + n) % kCompletionQueue);
  }
  v.writes_begin[kCompletionQueue] = static_cast<uint16_t>(kCompletionQueue * per_pos);
}

// Another task ran and left nothing of ours in the caches. Our dirty lines were written back at
// its expense, so they are dropped without a castout here. Checked when a block is entered, so a
// flush lands within one block of its interval; a long stall inside one block may cross several
// interval boundaries, and each counts as a flush.
void TimingModel::flush_caches() {
  icache_.invalidate_all();
  ++icache_generation_;
  dcache_.invalidate_all();
  l2_.invalidate_all();
  const uint64_t interval = profile_.cache_flush_interval_cycles;
  stats_.cache_flushes += (cycle_ - next_flush_) / interval + 1;
  next_flush_ = (cycle_ / interval + 1) * interval;
}

uint32_t pack(Insn id) {
  using namespace packed;
  const InsnTiming& t = timing_of(id);
  uint32_t w = t.latency | (uint32_t{t.repeat} << kRepeatShift) |
               (static_cast<uint32_t>(t.unit) << kUnitShift);
  switch (t.behaviour) {
    case Behaviour::Plain:
      break;
    case Behaviour::MulByOperandSize:
      w |= kSlow | kCaptureRb;
      break;
    case Behaviour::Load:
      w |= kLoad | kCaptureAddress;
      break;
    case Behaviour::LoadUpdate:
      w |= kLoad | kUpdate | kCaptureAddress;
      break;
    case Behaviour::Store:
      w |= kStore | kCaptureAddress;
      break;
    case Behaviour::StoreUpdate:
      w |= kStore | kUpdate | kCaptureAddress;
      break;
    case Behaviour::LoadMultiple:
    case Behaviour::StoreMultiple:
      w |= kSlow | kWaitForAll | kCaptureAddress;
      break;
    case Behaviour::CacheLine:
      w |= kSlow | kCaptureAddress;
      break;
    case Behaviour::Serialising:
      w |= kWaitForAll | kHoldAfter;
      break;
    case Behaviour::Branch:
      w |= kBranch;
      break;
  }
  return w;
}

void TimingModel::adjust(const DecodedOp& op, uint32_t input, const Cpu& c, const InsnTiming& t,
                         uint64_t start, uint32_t& latency, uint32_t& repeat) {
  switch (t.behaviour) {
    case Behaviour::MulByOperandSize:
      latency = repeat = multiply_latency(op.id, input);
      return;
    case Behaviour::LoadMultiple:
    case Behaviour::StoreMultiple: {
      // FACTS.md section 6: 2 + n, n registers moved; every line touched goes through the D-cache.
      uint32_t n = 32 - op.w.rt();
      if (op.id == Insn::lswi || op.id == Insn::stswi) n = ((op.w.rb() ? op.w.rb() : 32) + 3) / 4;
      if (op.id == Insn::lswx || op.id == Insn::stswx) n = (c.xer_byte_count + 3) / 4;
      uint32_t extra = 0;
      for (uint32_t i = 0; i < n; i += 8) {
        extra += data_access(input + 4 * i, t.behaviour == Behaviour::StoreMultiple, start);
      }
      latency = 2 + n + extra;
      repeat = latency;
      return;
    }
    case Behaviour::CacheLine:
      dcache_.access(input >> 5, true);  // dcbz establishes the line without reading memory
      return;
    case Behaviour::Load:
    case Behaviour::LoadUpdate:
    case Behaviour::Store:
    case Behaviour::StoreUpdate:
    case Behaviour::Plain:
    case Behaviour::Serialising:
    case Behaviour::Branch:
      return;
  }
}

uint32_t TimingModel::data_access_slow(uint32_t line, bool is_store, uint64_t start) {
  const Cache::Access a = dcache_.access(line, is_store);
  if (a.hit) return 0;
  ++stats_.dcache_misses;
  const uint64_t miss_start = std::max(start, dside_free_);
  const uint32_t penalty = miss_penalty(line, a.castout, false);
  dside_free_ = miss_start + penalty;
  return static_cast<uint32_t>(miss_start - start) + penalty;
}

uint32_t TimingModel::miss_penalty(uint32_t line, bool castout, bool) {
  uint32_t source = profile_.memory_latency_cycles();
  if (profile_.l2_enabled) {
    // FACTS.md section 6: a miss in both refills both.
    if (l2_.access(line, false).hit) {
      source = profile_.l2_latency_cycles;
    } else {
      ++stats_.l2_misses;
    }
  }
  return source + profile_.l1_reload_cycles + (castout ? profile_.l1_castout_cycles : 0);
}

void TimingModel::fetch_line(uint32_t line) {
  ++icache_generation_;
  if (icache_.access(line, false).hit) return;
  ++stats_.icache_misses;
  cycle_ += miss_penalty(line, false, true);
  slot_ = 0;
}

// A taken branch ends the dispatch group; a BTIC miss costs the fetch of the target. Only a
// miss changes the BTIC (a hit leaves it as it is), so a branch found in it, or entered, since
// its last change is found again without the lookup (inlined: most taken branches).
inline void TimingModel::taken_redirect(Block& b) {
  if (b.btic_generation != btic_generation_) btic_lookup(b);
  cycle_ += 1;
  slot_ = 0;
}

void TimingModel::btic_lookup(Block& b) {
  const uint32_t pc = b.ops.back().pc;
  const uint32_t set = (pc >> 2) & 15;
  // The set's four tags in one SSE2 compare.
  const __m128i tags = _mm_loadu_si128(reinterpret_cast<const __m128i*>(btic_[set]));
  const bool hit =
      _mm_movemask_epi8(_mm_cmpeq_epi32(tags, _mm_set1_epi32(static_cast<int>(pc)))) != 0;
  if (!hit) {
    ++stats_.btic_misses;
    btic_[set][btic_next_[set]] = pc;
    btic_next_[set] = (btic_next_[set] + 1) & 3;
    ++btic_generation_;
    cycle_ += profile_.btic_miss_cycles;
  }
  b.btic_generation = btic_generation_;
}

// The branch that ends a block, its kind and fields fixed when the block is decoded
// (branch_timer()): kKind 0 b, 1 bc, 2 bclr, 3 bcctr; whether it waits for a CR field and for CTR
// (BO), and LK.
template <int kKind, bool kUsesCr, bool kUsesCtr, bool kLk>
void TimingModel::branch(Block& b, bool taken) {
  const DecodedOp& op = b.ops.back();
  ++stats_.branches;
  if (kLk) sb_.ready[kLr] = cycle_ + 1;
  if (kKind == 0) {
    taken_redirect(b);
    return;
  }
  const uint64_t condition_ready =
      std::max(kUsesCr ? sb_.ready[op.use.src[0]] : 0, kUsesCtr ? sb_.ready[kCtr] : 0);
  if (condition_ready > cycle_) {
    // Not resolvable at dispatch: predict with the BHT, pay the refetch when wrong.
    uint8_t& counter = bht_[(op.pc >> 2) & 511];
    const bool predicted_taken = counter >= 2;
    counter = taken ? std::min<uint8_t>(counter + 1, 3) : (counter ? counter - 1 : 0);
    if (predicted_taken != taken) {
      ++stats_.branch_mispredicts;
      cycle_ = condition_ready + profile_.mispredict_refetch_cycles;
      slot_ = 0;
      return;
    }
  }
  if (!taken) return;
  if (kKind == 1) {
    taken_redirect(b);
    return;
  }
  // bclr / bcctr: the target comes from LR / CTR, once it is written.
  const uint64_t target_ready = sb_.ready[kKind == 2 ? kLr : kCtr];
  cycle_ = std::max(cycle_, target_ready) + profile_.indirect_branch_cycles;
  slot_ = 0;
}

namespace {
template <int kKind, bool kUsesCr, bool kUsesCtr>
BranchTimer timer_for(bool lk) {
  return lk ? &TimingModel::time_branch<kKind, kUsesCr, kUsesCtr, true>
            : &TimingModel::time_branch<kKind, kUsesCr, kUsesCtr, false>;
}
template <int kKind>
BranchTimer timer_for(bool uses_cr, bool uses_ctr, bool lk) {
  if (uses_cr)
    return uses_ctr ? timer_for<kKind, true, true>(lk) : timer_for<kKind, true, false>(lk);
  return uses_ctr ? timer_for<kKind, false, true>(lk) : timer_for<kKind, false, false>(lk);
}
}  // namespace

BranchTimer branch_timer(const DecodedOp& op) {
  const uint32_t bo = op.w.rt();
  const bool uses_cr = !(bo & kBoIgnoreCr), lk = op.w.lk();
  const bool uses_ctr = op.id != Insn::bcctr && !(bo & kBoKeepCtr);
  switch (op.id) {
    case Insn::b:
      return timer_for<0>(false, false, lk);
    case Insn::bc:
      return timer_for<1>(uses_cr, uses_ctr, lk);
    case Insn::bclr:
      return timer_for<2>(uses_cr, uses_ctr, lk);
    case Insn::bcctr:
      return timer_for<3>(uses_cr, false, lk);
    default:
      return nullptr;
  }
}

}  // namespace rp::emu::timing
