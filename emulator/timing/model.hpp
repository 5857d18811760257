#pragma once
// The RAD750 timing model (docs/timing-model.md). It never changes architected state. The run
// loop lets the model time each instruction just before it executes (issue_next: the model reads
// what it needs, effective address or multiplier, from the registers as they are then), and
// reports the branch outcome after the block's branch ran (branch); the model answers "how many
// core cycles so far". A system call or time-base read at the end of a block therefore sees the
// block's cycles.
//
// Model: in-order dispatch of 2 instructions per cycle plus a folded branch; an instruction issues
// when its operands are ready (register scoreboard), its unit is free and a completion-queue entry
// is free; completion is in order, 2 per cycle, from a 6-entry queue. Caches, BHT and BTIC as in
// FACTS.md section 6.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "emulator/isa/op.hpp"
#include "emulator/timing/cache.hpp"
#include "emulator/timing/latency_table.hpp"
#include "emulator/timing/profile.hpp"

namespace rp::emu::timing {

struct TimingStats {
  uint64_t icache_misses = 0;
  uint64_t dcache_misses = 0;
  uint64_t l2_misses = 0;
  uint64_t branches = 0;
  uint64_t branch_mispredicts = 0;
  uint64_t btic_misses = 0;
  uint64_t cache_flushes = 0;  // profile cache_flush_interval_cycles
};

// An instruction's timing-table row packed into DecodedOp::timing when its block is decoded, so
// the hot path reads one word it already has instead of indexing the table and testing the
// behaviour several times. Layout: latency (bits 0-7), repeat (8-15), unit (16-19), flags above.
namespace packed {
constexpr uint32_t kLatencyMask = 0xFF, kRepeatShift = 8, kUnitShift = 16;
constexpr uint32_t kWaitForAll = 1u << 20;  // serialising, multiple, string: wait for completion
constexpr uint32_t kHoldAfter = 1u << 21;   // serialising: later instructions wait for it
constexpr uint32_t kLoad = 1u << 22;        // D-cache read at the captured address
constexpr uint32_t kStore = 1u << 23;       // D-cache write at the captured address
constexpr uint32_t kUpdate = 1u << 24;      // RA (second destination) ready after one cycle
constexpr uint32_t kSlow = 1u << 25;        // multiply early exit, multiple/string, dcbz
constexpr uint32_t kBranch = 1u << 26;      // timed by branch(), not issue()
constexpr uint32_t kCaptureAddress = 1u << 27;
constexpr uint32_t kCaptureRb = 1u << 28;
}  // namespace packed
uint32_t pack(Insn id);
// The timing of a block's last op when it is a branch, its kind and fields fixed (model.cpp);
// null for any other op.
BranchTimer branch_timer(const DecodedOp& op);

// Block schedules (docs/timing-model.md, "Block schedules"). Whenever a block's loads and stores
// hit the D-cache, what issue() does in it depends only on the scoreboard and dispatch
// state at entry, relative to the entry cycle, with every time at or before the entry cycle
// equivalent to it (only which integer unit is free first still tells such times apart). That
// entry state is known without reading the scoreboard in two cases: the pipeline is drained
// (nothing issued earlier completes after the entry cycle), or the previous block was itself
// timed by a schedule entered in a known state, and this block is entered a known number of
// cycles after that one in a known dispatch slot. A schedule records, once per entry state,
// what issue() itself wrote on a scratch scoreboard; the run loop replays it relative to the
// entry cycle. The first access that misses the D-cache stops the replay there: the ops before
// it are replayed, the full model times the rest, and the next block needs a drained entry.
// One issued instruction (none for the branch that ends a block: branch() times it).
struct OpEffect {
  uint8_t dst0, dst1, unit;
  // Relative to the entry cycle: what issue() wrote, and the dispatch state after the op.
  uint32_t done, dst1_ready, unit_free, at, cycle, last_complete;
  uint32_t slot, completed_in_cycle;
};
// Laid out for the run loop: what a replay and the chain lookup read comes first, in the
// variant's first 128 bytes (the flight cycle's thousands of schedules do not stay in the host's
// L1 D-cache, so a replay's cost is largely its misses); what building and reading entry states
// uses comes after. (Aligning it to 64 bytes gave more misses, not fewer: 4 % on the flight.)
struct ScheduleVariant {
  // The whole block's effect, each time written once (relative to the entry cycle), by the
  // completion-queue position p at entry: the last ready time of each resource written, the last
  // free time of each unit used and the block's last min(issued, 6) completion-queue entries, as
  // (Scoreboard::times() index, time) in writes[writes_begin[p], writes_begin[p + 1]), and the
  // queue position after the block in cq_pos_after[p]. The six lists share one allocation, sized
  // once: a one-cycle flight run builds most of its schedules, so their allocations and the
  // pages they touch count (docs/performance.md, "Issue 12, sixth step"). Then the dispatch
  // state after the block's last issued instruction.
  struct Write {
    uint8_t index;  // Scoreboard::times()
    uint16_t time;  // fits: TimingModel::kMaxScheduleTime
  };
  std::unique_ptr<Write[]> writes;
  uint16_t writes_begin[6 + 1] = {};  // 6: TimingModel::kCompletionQueue
  uint8_t cq_pos_after[6] = {};
  bool issues = false;  // false for a block that is a lone branch
  // A block with early-exit multiplies: this entry state's schedules, one per sequence of their
  // latencies (TimingModel::resolve()); the entry state alone does not time the block.
  uint8_t multiplies = 0;
  struct Exit {
    uint32_t cycle, slot, last_complete, completed_in_cycle;
  } exit{};
  // The last successors entered straight after this schedule ran to its end: block, the key
  // (cycles from this block's entry to the successor's, times 4, plus the successor's entry
  // slot; links whose distance does not fit are not kept), its schedule.
  static constexpr int kNext = 4;
  static constexpr uint64_t kMaxNextDelta = (uint64_t{1} << 30) - 1;
  static uint32_t next_key(uint64_t delta, uint32_t slot) {
    return delta <= kMaxNextDelta ? static_cast<uint32_t>(delta << 2 | slot) : ~0u;  // slot < 3
  }
  uint32_t next_keys[kNext] = {~0u, ~0u, ~0u, ~0u};
  const Block* next_block[kNext] = {};
  const ScheduleVariant* next_variant[kNext] = {};

  // The entry state, times relative to the entry cycle, those at or before it left out: pairs
  // (EntryKey, value) in key order, and their hash.
  std::vector<std::pair<uint32_t, uint32_t>> entry;
  uint64_t entry_hash = 0;
  // Op by op (the branch that ends a block has none), for a replay cut short by a D-cache miss
  // and for a live-in entry's.
  std::vector<OpEffect> effects;
  mutable std::vector<std::pair<uint64_t, std::unique_ptr<ScheduleVariant>>> by_latency;
};
static_assert(offsetof(ScheduleVariant, next_block) == 64,
              "ScheduleVariant: a replay's fields and the chain keys in the first 64 bytes");
struct BlockSchedule {
  bool eligible = false;
  int multiplies = 0;  // early-exit multiplies (at most TimingModel::kMaxMultiplies)
  bool full = false;   // a 65th entry state was seen: entry states are no longer read
  const ScheduleVariant* drained[6] = {};  // by entry slot (0-2) x IU2 free before IU1
  std::vector<std::unique_ptr<ScheduleVariant>> variants;  // every entry state seen, at most 64
  // What issue() reads of the entry state in this block (a live-in entry, TimingModel::
  // first_schedule_for): the scoreboard times (Scoreboard::times() indices, ascending) of the
  // resources read before the block writes them and of the units it uses, how many queue entries
  // its first instructions take, and whether it picks the first free integer unit.
  std::vector<uint8_t> live_times;
  int queue_reads = 0;
  bool picks_iu = false;
  // An upper bound on how far past the latest time of its entry state the block's schedule
  // reaches: each instruction dispatches at most a cycle after the latest time so far and
  // completes at most latency + repeat + 1 later (multiplies taken at their longest).
  uint32_t time_span = 0;
  // The live-in entry states met most recently, direct-mapped by their hash: each as its key
  // (TimingModel::live_in_variant(), key_length words at slot * key_length in keys) and schedule.
  static constexpr int kLiveSlots = 16;
  int key_length = 0;
  uint64_t live_hash[kLiveSlots] = {};
  const ScheduleVariant* live_variant[kLiveSlots] = {};
  std::vector<uint32_t> live_keys;
};

class TimingModel {
 public:
  static constexpr int kCompletionQueue = 6;  // FACTS.md section 6: 6-entry completion queue
  static constexpr int kDispatchWidth = 2;    // 2 instructions + 1 folded branch per cycle
  static constexpr int kCompleteWidth = 2;

  explicit TimingModel(const TimingProfile& profile);

  // Called by the run loop before an instruction executes: the value the model will need.
  static uint32_t capture(const DecodedOp& op, const Cpu& c) {
    if (op.timing & packed::kCaptureAddress) return effective_address(op, c);
    if (op.timing & packed::kCaptureRb) return c.gpr[op.rb];
    return 0;
  }

  // Instruction fetch for a block about to execute (I-cache). A block whose lines were all its
  // sets' MRU lines when the I-cache last changed (icache_generation_) still finds them so, and
  // a fetch would leave the cache as it is: its lines are checked again only after a change.
  __attribute__((always_inline)) void enter_block(Block& b) {
    if (__builtin_expect(cycle_ >= next_flush_, 0)) flush_caches();
    if (b.icache_generation == icache_generation_) return;
    const uint32_t first = b.start >> 5, last = (b.end - 1) >> 5;
    bool fetched = false;
    for (uint32_t line = first; line <= last; ++line) {
      if (!icache_.is_mru(line, false)) {
        fetch_line(line);
        fetched = true;
      }
    }
    // (After a fetch, one of the block's lines may have left its set's MRU place in a cache
    // with fewer sets than the block has lines: the next entry checks again.)
    if (!fetched) b.icache_generation = icache_generation_;
  }

  // When each register (scoreboard resource) is ready, each unit free, each completion-queue
  // entry free: what issue() reads and writes besides the dispatch state.
  struct Scoreboard {
    uint64_t ready[kResourceCount] = {};
    uint64_t unit_free[kUnitCount] = {};
    uint64_t completion_queue[kCompletionQueue] = {};
    // ready, unit_free and completion_queue as one array (unit u at kResourceCount + u, queue
    // entry j at kQueueTimes + j), for a schedule's replay.
    uint64_t* times() { return ready; }
  };
  static constexpr int kQueueTimes = kResourceCount + kUnitCount;
  static_assert(offsetof(Scoreboard, unit_free) == kResourceCount * sizeof(uint64_t) &&
                    offsetof(Scoreboard, completion_queue) == kQueueTimes * sizeof(uint64_t),
                "Scoreboard::times(): one array");

  // The dispatch state, held by the run loop in locals while the full model times a block op
  // by op (so the model's members are not stored and reloaded around every call to the
  // semantics) and handed back before the block's last instruction executes. A schedule's
  // replay updates the model's own (replay()): one copy fewer per block.
  struct Dispatch {
    uint64_t cycle;  // the cycle the most recent instruction dispatched in
    uint32_t slot;   // instructions dispatched in that cycle
    uint64_t last_complete;
    uint32_t completed_in_cycle;
    int cq_pos;
  };
  Dispatch dispatch_state() const {
    return {cycle_, slot_, last_complete_, completed_in_cycle_, cq_pos_};
  }
  void set_dispatch_state(const Dispatch& d) {
    cycle_ = d.cycle;
    slot_ = d.slot;
    last_complete_ = d.last_complete;
    completed_in_cycle_ = d.completed_in_cycle;
    cq_pos_ = d.cq_pos;
  }

  // One instruction, just before it executes (so its input is read from the registers as they
  // are then). Branches are timed by branch().
  __attribute__((always_inline)) void issue_next(Dispatch& d, const DecodedOp& op, const Cpu& c) {
    if (!(op.timing & packed::kBranch)) issue(d, sb_, op, c);
  }

  // What a run that ends inside a block reports: a fault before the block's last instruction
  // leaves the block untimed (its dispatch state was never handed back), but data misses are
  // counted as they happen, so the run loop keeps their counts at block entry and restores them.
  struct Checkpoint {
    uint64_t dcache_misses, l2_misses;
  };
  Checkpoint checkpoint() const { return {stats_.dcache_misses, stats_.l2_misses}; }
  void restore(const Checkpoint& k) {
    stats_.dcache_misses = k.dcache_misses;
    stats_.l2_misses = k.l2_misses;
  }

  // ---- Block schedules (above) ----
  // The schedule for block b entered in the model's dispatch state, or null when the full
  // model must time it.
  __attribute__((always_inline)) const ScheduleVariant* schedule_for(Block& b) {
    const ScheduleVariant* previous = chain_;
    chain_ = nullptr;  // until a replay runs to the end of this block
    if (previous) {
      const uint32_t key = ScheduleVariant::next_key(cycle_ - chain_entry_, slot_);
      for (int i = 0; i < ScheduleVariant::kNext; ++i) {
        if (previous->next_keys[i] == key && previous->next_block[i] == &b) {
          chainable_ = true;
          return previous->next_variant[i];
        }
      }
    }
    return first_schedule_for(b, dispatch_state(), previous);
  }
  // True unless op is a load or store that misses the D-cache, the only case a schedule cannot
  // answer. A hit outside the set's MRU line updates the cache as issue() would.
  __attribute__((always_inline)) bool hits_dcache(const DecodedOp& op, const Cpu& c) {
    using namespace packed;
    if (!(op.timing & (kLoad | kStore))) return true;
    const uint32_t line = effective_address(op, c) >> 5;
    const bool is_store = op.timing & kStore;
    return dcache_.is_mru(line, is_store) || dcache_.access_if_hit(line, is_store);
  }
  // The D-cache lines whose access leaves the cache as it is (each set's MRU line): a
  // threaded run's filter (Cpu::access_filter), as hits_dcache() checks first.
  Cpu::AccessFilter dcache_filter() const {
    return {dcache_.mru_lines(), dcache_.mru_dirty(), dcache_.set_mask()};
  }
  // The two operand-dependent instructions a schedule times, met by the run loop in a scheduled
  // block before they execute: an early-exit multiply appends its latency (from its multiplier,
  // as issue() reads it) to code, three bits each; dcbz establishes its line in the D-cache as
  // issue() would (its own time does not depend on the cache).
  void note_slow(const DecodedOp& op, const Cpu& c, uint64_t& code);  // out of line: rare
  // For a block with multiplies (v.multiplies), the schedule for their latencies in code, noted
  // by note_slow() for the ops before `executed` (the rest, after a D-cache miss the full model
  // times, are taken as the shortest).
  const ScheduleVariant& resolve(const ScheduleVariant& v, const Block& b, uint64_t code,
                                 size_t executed);
  static uint32_t multiply_latency(Insn id, uint32_t rb);
  static constexpr int kMaxMultiplies = 21;  // 3 bits each in the code of resolve()
  // A schedule's times, relative to its entry, are kept in 16 bits (half the bytes a replay
  // reads); an entry state whose latest time plus the block's time_span does not fit is timed by
  // the full model instead (never with the built-in profiles' latencies).
  static constexpr uint32_t kMaxScheduleTime = 0xFFFF;

  // Applies a whole schedule to the scoreboard and the dispatch state (the entry state): each
  // time it writes, once.
  __attribute__((always_inline)) void replay(const ScheduleVariant& v) {
    if (__builtin_expect(!chainable_, 0)) {
      replay_live_in(v);
      return;
    }
    const uint64_t entry = cycle_;
    const int cq_pos = cq_pos_;
    chain_ = &v;
    chain_entry_ = entry;
    uint64_t* const times = sb_.times();
    const auto* w = v.writes.get() + v.writes_begin[cq_pos];
    const auto* const end = v.writes.get() + v.writes_begin[cq_pos + 1];
#pragma GCC unroll 4
    for (; w != end; ++w) times[w->index] = entry + w->time;
    cq_pos_ = v.cq_pos_after[cq_pos];
    if (!v.issues) return;
    cycle_ = entry + v.exit.cycle;
    slot_ = v.exit.slot;
    last_complete_ = entry + v.exit.last_complete;
    completed_in_cycle_ = v.exit.completed_in_cycle;
  }
  // Applies the first n ops of a schedule (an access among the rest missed), op by op.
  void replay_prefix(const ScheduleVariant& v, size_t n, Dispatch& d) {
    const uint64_t entry = d.cycle;
    const OpEffect* last = nullptr;
    for (size_t i = 0; i < n; ++i) {
      const OpEffect& e = v.effects[i];
      sb_.ready[e.dst0] = entry + e.done;
      sb_.ready[e.dst1] = entry + e.dst1_ready;
      sb_.unit_free[e.unit] = entry + e.unit_free;
      sb_.completion_queue[d.cq_pos] = entry + e.at;
      d.cq_pos = d.cq_pos == kCompletionQueue - 1 ? 0 : d.cq_pos + 1;
      last = &e;
    }
    if (!last) return;
    d.cycle = entry + last->cycle;
    d.slot = last->slot;
    d.last_complete = entry + last->last_complete;
    d.completed_in_cycle = last->completed_in_cycle;
  }

  // A branch ending the block, after its semantics ran: taken or not (ignored for b). Through
  // the block's BranchTimer (branch_timer()), which fixes the branch's kind and fields.
  template <int kKind, bool kUsesCr, bool kUsesCtr, bool kLk>
  static void time_branch(TimingModel& m, Block& b, bool taken) {
    m.branch<kKind, kUsesCr, kUsesCtr, kLk>(b, taken);
  }

  // The kernel's share of a system call (after sc issued).
  void system_call() {
    cycle_ = std::max(cycle_, last_complete_) + profile_.syscall_cycles;
    slot_ = 0;
  }

  // Decoded code was dropped (and with it every schedule).
  void forget_schedules() {
    chain_ = nullptr;
  }

  // Cycles until everything issued so far has completed.
  uint64_t cycles() const {
    return std::max(cycle_, last_complete_);
  }
  const TimingStats& stats() const {
    return stats_;
  }
  const TimingProfile& profile() const {
    return profile_;
  }

 private:
  static uint32_t effective_address(const DecodedOp& op, const Cpu& c) {
    return op.effective_address(c);
  }

  // The instruction's input (capture) is read only by the ops that need one, inside the branch
  // that uses it: the registers are those just before the instruction executes either way. With
  // kAssumeHit (building a block schedule, below) every load and store hits its set's MRU line
  // and no kSlow op is passed in: the scoreboard sb is then a scratch copy, never the model's.
  // fixed_latency (kAssumeHit only): the early-exit latency of a multiply, from the code of
  // resolve().
  template <bool kAssumeHit = false>
  __attribute__((always_inline)) int issue(Dispatch& d, Scoreboard& sb, const DecodedOp& op,
                                           const Cpu& c, uint32_t fixed_latency = 0) {
    using namespace packed;
    const uint32_t tw = op.timing;
    const uint64_t operands = std::max(std::max(sb.ready[op.use.src[0]], sb.ready[op.use.src[1]]),
                                       sb.ready[op.use.src[2]]);
    uint64_t start = std::max(std::max(d.cycle, operands), sb.completion_queue[d.cq_pos]);
    int unit = static_cast<int>((tw >> kUnitShift) & 0xF);
    if (unit == static_cast<int>(Unit::AnyIU)) {
      unit = sb.unit_free[int(Unit::IU2)] < sb.unit_free[int(Unit::IU1)] ? int(Unit::IU2)
                                                                         : int(Unit::IU1);
    }
    start = std::max(start, sb.unit_free[unit]);
    if (tw & kWaitForAll) start = std::max(start, d.last_complete);
    // In-order dispatch: at most two instructions a cycle, never before the previous one.
    if (start > d.cycle) {
      d.cycle = start;
      d.slot = 0;
    } else if (d.slot == kDispatchWidth) {
      start = ++d.cycle;
      d.slot = 0;
    }
    ++d.slot;
    uint32_t latency = tw & kLatencyMask, repeat = (tw >> kRepeatShift) & 0xFF;
    if (kAssumeHit && fixed_latency) latency = repeat = fixed_latency;
    if (!kAssumeHit && (tw & (kLoad | kStore | kSlow))) {
      if (tw & kLoad) {
        latency += data_access(effective_address(op, c), false, start);
      } else if (tw & kStore) {
        data_access(effective_address(op, c), true, start);
      } else {
        adjust(op, capture(op, c), c, rows_[static_cast<int>(op.id)], start, latency, repeat);
      }
    }
    sb.unit_free[unit] = start + repeat;
    const uint64_t done = start + latency;
    sb.ready[op.use.dst[0]] = done;
    sb.ready[op.use.dst[1]] = (tw & kUpdate) ? start + 1 : done;
    // In-order completion, two per cycle; the queue entry frees when the instruction completes.
    uint64_t at = std::max(done, d.last_complete);
    if (at == d.last_complete) {
      if (++d.completed_in_cycle > kCompleteWidth) {
        ++at;
        d.completed_in_cycle = 1;
      }
    } else {
      d.completed_in_cycle = 1;
    }
    d.last_complete = at;
    sb.completion_queue[d.cq_pos] = at;
    d.cq_pos = d.cq_pos == kCompletionQueue - 1 ? 0 : d.cq_pos + 1;
    if (tw & kHoldAfter) {
      d.cycle = std::max(d.cycle, done);
      d.slot = 0;
    }
    return unit;
  }

  // Extra cycles before a load's data is available (0 on a hit).
  uint32_t data_access(uint32_t ea, bool is_store, uint64_t start) {
    if (dcache_.is_mru(ea >> 5, is_store)) return 0;
    return data_access_slow(ea >> 5, is_store, start);
  }
  const ScheduleVariant* first_schedule_for(Block& b, const Dispatch& d,
                                            const ScheduleVariant* previous);
  void replay_live_in(const ScheduleVariant& v);
  BlockSchedule* new_schedule(Block& b) const;
  const ScheduleVariant* variant_for_entry(const Block& b, BlockSchedule& s, const Dispatch& d,
                                           bool live_in_only);
  static void find_live_in(const Block& b, BlockSchedule& s);
  const ScheduleVariant* live_in_variant(const Block& b, BlockSchedule& s, const Dispatch& d);
  void build_schedule(const Block& b, ScheduleVariant& v, uint64_t latencies);
  uint32_t data_access_slow(uint32_t line, bool is_store, uint64_t start);
  void adjust(const DecodedOp& op, uint32_t input, const Cpu& c, const InsnTiming& t,
              uint64_t start, uint32_t& latency, uint32_t& repeat);
  uint32_t miss_penalty(uint32_t line, bool castout, bool is_instruction);
  void fetch_line(uint32_t line);
  void taken_redirect(Block& b);
  void btic_lookup(Block& b);
  template <int kKind, bool kUsesCr, bool kUsesCtr, bool kLk>
  void branch(Block& b, bool taken);
  void flush_caches();

  TimingProfile profile_;
  const InsnTiming* rows_;
  // Block schedules rely on every unit being free by the time its instruction completes and on
  // every result taking a cycle (1 <= latency, repeat <= latency in every row of the timing
  // table): checked once, at construction.
  bool schedules_exact_ = true;
  const ScheduleVariant* chain_ = nullptr;  // the schedule that timed the last block to its end
  uint64_t chain_entry_ = 0;                // that block's entry cycle
  // The schedule schedule_for() returned was found by the whole entry state (chained or
  // drained), so the successor's entry state is known after its replay; false for a live-in
  // entry.
  bool chainable_ = false;
  std::vector<std::pair<uint32_t, uint32_t>> entry_scratch_;  // variant_for_entry's
  uint64_t cycle_ = 0;  // the cycle the most recent instruction dispatched in
  uint32_t slot_ = 0;   // instructions dispatched in cycle_
  Scoreboard sb_;
  int cq_pos_ = 0;
  uint64_t last_complete_ = 0;
  uint32_t completed_in_cycle_ = 0;
  Cache icache_, dcache_, l2_;
  // Counts the changes to the I-cache (every fetch_line(), every flush): Block::
  // icache_generation is compared with it.
  uint64_t icache_generation_ = 0;
  uint64_t dside_free_ = 0;  // one outstanding miss per side (FACTS.md section 6)
  uint64_t next_flush_;      // cycle of the next cache flush (never when the interval is 0)
  uint8_t bht_[512];         // 2-bit counters
  uint32_t btic_[16][4];     // 64 entries, 4-way: the branch addresses (odd: empty)
  uint8_t btic_next_[16] = {};
  uint64_t btic_generation_ = 0;  // counts the BTIC's changes (Block::btic_generation)
  TimingStats stats_;
};

static_assert(sizeof ScheduleVariant::cq_pos_after == TimingModel::kCompletionQueue,
              "ScheduleVariant::writes: one list per completion-queue position");

}  // namespace rp::emu::timing
