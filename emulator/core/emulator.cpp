#include "emulator/core/emulator.hpp"

#include <capstone/capstone.h>
#include <setjmp.h>
#include <signal.h>
#include <time.h>
#include <xmmintrin.h>

#include <algorithm>
#include <chrono>
#include <cinttypes>
#include <cstdio>
#include <stdexcept>
#include <unordered_map>

#include "emulator/isa/decode.hpp"
#include "emulator/isa/fpu.hpp"
#include "emulator/isa/semantics.hpp"
#include "emulator/timing/model.hpp"

namespace rp::emu {

namespace {

constexpr size_t kMaxBlockOps = 128;
constexpr size_t kLookupSlots = 1 << 14;  // direct-mapped front of the block map

// The time base and the performance counters (UPMC1, UPMC2): reading them ends a block.
bool reads_time_base(const DecodedOp& op) {
  const uint32_t spr = op.w.spr();
  return (op.id == Insn::mftb || op.id == Insn::mfspr) &&
         (spr == 268 || spr == 269 || spr == 937 || spr == 938);
}

}  // namespace

std::string disassemble(uint32_t word, uint32_t pc) {
  csh handle;
  if (cs_open(CS_ARCH_PPC, static_cast<cs_mode>(CS_MODE_32 | CS_MODE_BIG_ENDIAN), &handle) !=
      CS_ERR_OK) {
    return "?";
  }
  const uint8_t bytes[4] = {static_cast<uint8_t>(word >> 24), static_cast<uint8_t>(word >> 16),
                            static_cast<uint8_t>(word >> 8), static_cast<uint8_t>(word)};
  cs_insn* insn = nullptr;
  std::string text = "?";
  if (cs_disasm(handle, bytes, 4, pc, 1, &insn) == 1) {
    text = std::string(insn->mnemonic) + (insn->op_str[0] ? " " : "") + insn->op_str;
    cs_free(insn, 1);
  }
  cs_close(&handle);
  return text;
}

class Emulator::Impl final : public CpuEnvironment {
 public:
  explicit Impl(EmulatorOptions options)
      : options_(std::move(options)), process_(memory_, [this] { return now_ns(); }) {
    program_ = load_elf(options_.process.program_path, memory_, &symbols_);
    cpu_.mem = &memory_;
    cpu_.env = this;
    code_pages_.assign(size_t{1} << 17, 0);  // one bit per 4 KiB page of the 4 GiB guest space
    cpu_.code_pages = code_pages_.data();
    if (options_.timing) {
      model_ = std::make_unique<timing::TimingModel>(options_.profile);
      cpu_.access_filter = model_->dcache_filter();
    }
    if (!options_.trace_path.empty()) {
      trace_ = std::fopen(options_.trace_path.c_str(), "w");
      if (!trace_) throw std::runtime_error("cannot write trace file " + options_.trace_path);
    }
    lookup_.assign(kLookupSlots, {1, nullptr});
    for (const auto& [fd, device] : options_.devices) process_.attach_device(fd, device);
    process_.start(cpu_, program_, options_.process);
  }

  ~Impl() override {
    if (trace_) std::fclose(trace_);
  }

  RunResult run() {
    // Host timing first: its own floating point must not leave flags for the guest's FPSCR.
    const auto t0 = std::chrono::steady_clock::now();
    const double cpu0 = process_cpu_seconds();
    const uint32_t host_csr = _mm_getcsr();
    _mm_setcsr(fpscr::host_csr_for(cpu_.fpscr));
    FaultGuard guard(this);
    StopSignalGuard stop_signals(options_.stop_on_signals);
    cpu_.poll_at = 0;  // the first block boundary polls
    if (sigsetjmp(fault_jump_, 1) == 0) {
      if (trace_) {
        model_ ? run_loop<true, true>() : run_loop<false, true>();
      } else {
        model_ ? run_loop<true, false>() : run_loop<false, false>();
      }
    } else {
      report_fault();
    }
    fpscr::fold_host_flags(cpu_);
    _mm_setcsr(host_csr);
    const double host_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double cpu_seconds = process_cpu_seconds() - cpu0;
    if (options_.profile_functions) fold_profile();
    return result(host_seconds, cpu_seconds);
  }

  // ---- CpuEnvironment ----
  void system_call() override {
    fpscr::fold_host_flags(cpu_);  // the guest's flags, before our own code touches the FPU
    process_.system_call(cpu_);
    if (model_) model_->system_call();
    _mm_setcsr(fpscr::host_csr_for(cpu_.fpscr));
    // A signal that interrupted a blocking host call stops the run now, not 4096 instructions on.
    if (StopSignalGuard::pending()) cpu_.poll_at = 0;
    if (process_.exited()) {
      cpu_.stop = true;
      reason_ = process_.fatal_signal() ? StopReason::Signalled : StopReason::Exited;
    }
  }
  uint64_t time_base() override {
    return cycles_now() / options_.profile.cycles_per_timebase_tick();
  }
  uint64_t cycles_counted() override { return cycles_now(); }
  uint64_t instructions_completed() override { return cpu_.instructions; }
  void trap(uint32_t pc) override {
    stop_with(StopReason::Trap, pc, memory_.read32(pc), "trap (tw/twi condition true: SIGTRAP)");
  }
  void unimplemented(uint32_t pc, uint32_t word) override {
    if (is_750_user_instruction(word)) {
      stop_with(StopReason::Unimplemented, pc, word, "unimplemented instruction");
    } else {
      stop_with(StopReason::Illegal, pc, word, "illegal instruction");
      message_ += " (SIGILL)";
    }
  }

 private:
  struct LookupSlot {
    uint32_t pc;
    Block* block;
  };

  // A host SIGSEGV/SIGBUS inside guest memory is the guest's segmentation fault: leave the run
  // loop through fault_jump_ and report it. Faults anywhere else are the emulator's own and keep
  // their default action (the process dies with a core, as it should).
  class FaultGuard {
   public:
    explicit FaultGuard(Impl* impl) {
      active_ = impl;
      struct sigaction sa {};
      sa.sa_sigaction = &FaultGuard::on_fault;
      sa.sa_flags = SA_SIGINFO;
      sigemptyset(&sa.sa_mask);
      sigaction(SIGSEGV, &sa, &old_segv_);
      sigaction(SIGBUS, &sa, &old_bus_);
    }
    ~FaultGuard() {
      sigaction(SIGSEGV, &old_segv_, nullptr);
      sigaction(SIGBUS, &old_bus_, nullptr);
      active_ = nullptr;
    }
    FaultGuard(const FaultGuard&) = delete;
    FaultGuard& operator=(const FaultGuard&) = delete;

   private:
    static void on_fault(int sig, siginfo_t* info, void*) {
      Impl* impl = active_;
      uint32_t guest = 0;
      if (impl && impl->memory_.contains(info->si_addr, &guest)) {
        impl->fault_addr_ = guest;
        siglongjmp(impl->fault_jump_, 1);
      }
      signal(sig, SIG_DFL);  // not the guest's: re-fault with the default action
    }
    static inline Impl* active_ = nullptr;
    struct sigaction old_segv_ {
    }, old_bus_{};
  };

  // SIGINT/SIGTERM while running: remember the signal; the run loop stops at its next check
  // (within 4096 instructions). A second one while the first is pending has the default action
  // at once (the user insists, or the guest is stuck in a host call).
  class StopSignalGuard {
   public:
    explicit StopSignalGuard(bool enabled) : enabled_(enabled) {
      if (!enabled_) return;
      pending_ = 0;
      struct sigaction sa {};
      sa.sa_handler = &StopSignalGuard::on_signal;
      sa.sa_flags = 0;  // no SA_RESTART: a blocked host read returns EINTR
      sigemptyset(&sa.sa_mask);
      sigaction(SIGINT, &sa, &old_int_);
      sigaction(SIGTERM, &sa, &old_term_);
    }
    ~StopSignalGuard() {
      if (!enabled_) return;
      sigaction(SIGINT, &old_int_, nullptr);
      sigaction(SIGTERM, &old_term_, nullptr);
    }
    StopSignalGuard(const StopSignalGuard&) = delete;
    StopSignalGuard& operator=(const StopSignalGuard&) = delete;
    static int pending() { return pending_; }

   private:
    static void on_signal(int sig) {
      if (pending_) {
        signal(sig, SIG_DFL);
        raise(sig);
      }
      pending_ = sig;
    }
    bool enabled_;
    static inline volatile sig_atomic_t pending_ = 0;
    struct sigaction old_int_ {
    }, old_term_{};
  };

  // Checked when cpu_.instructions reaches cpu_.poll_at: every kPollInstructions, or exactly at the
  // instruction limit. True when the run must stop.
  static constexpr uint64_t kPollInstructions = 4096;
  bool poll_limits() {
    if (const int sig = StopSignalGuard::pending()) {
      stop_signal_ = sig;
      return stop_now(StopReason::Interrupted,
                      std::string("interrupted by ") + (sig == SIGINT ? "SIGINT" : "SIGTERM"));
    }
    const uint64_t max_i = options_.max_instructions;
    if (max_i && cpu_.instructions >= max_i) {
      return stop_now(StopReason::Limit,
                      "instruction limit reached: " + std::to_string(cpu_.instructions) +
                          " instructions (--max-instructions " + std::to_string(max_i) + ")");
    }
    const double max_s = options_.max_emulated_seconds;
    const double now_s = 1e-9 * static_cast<double>(now_ns() + process_.sleep_ns());
    if (max_s > 0 && now_s >= max_s) {
      char buf[160];
      std::snprintf(buf, sizeof buf,
                    "emulated time limit reached: %.9f s (--max-seconds %g) after %" PRIu64
                    " instructions",
                    now_s, max_s, cpu_.instructions);
      return stop_now(StopReason::Limit, buf);
    }
    cpu_.poll_at = cpu_.instructions + kPollInstructions;
    if (max_i) cpu_.poll_at = std::min(cpu_.poll_at, max_i);
    return false;
  }
  bool stop_now(StopReason reason, std::string message) {
    reason_ = reason;
    message_ = std::move(message);
    cpu_.stop = true;
    return true;
  }

  void report_fault() {
    const DecodedOp* op = cpu_.fault_op;
    // Instructions after the faulting one in its block did not retire (nor did it).
    auto it = blocks_.find(cpu_.pc);
    if (op && it != blocks_.end()) {
      const std::vector<DecodedOp>& ops = it->second->ops;
      if (op >= ops.data() && op < ops.data() + ops.size()) {
        cpu_.instructions -= static_cast<uint64_t>(ops.data() + ops.size() - op);
        if (model_ && op != &ops.back()) model_->restore(checkpoint_);  // untimed block
      }
    }
    const uint32_t pc = op ? op->pc : cpu_.pc;
    char where[64];
    std::snprintf(where, sizeof where, "segmentation fault: guest address 0x%08" PRIx32 ",",
                  fault_addr_);
    stop_with(StopReason::Fault, pc, op ? op->w.raw : 0, where);
    stopped_in_block_ = false;  // already accounted for above
    message_ += " (SIGSEGV)";
  }

  uint64_t cycles_now() const {
    // Without the model, time advances one cycle per instruction (docs/emulator.md).
    return model_ ? model_->cycles() : cpu_.instructions;
  }
  uint64_t now_ns() const {
    const unsigned __int128 ns = static_cast<unsigned __int128>(cycles_now()) * 1000000000u;
    return static_cast<uint64_t>(ns / static_cast<uint64_t>(options_.profile.clock_hz));
  }

  void stop_with(StopReason reason, uint32_t pc, uint32_t word, const char* what) {
    char buf[512];
    std::snprintf(buf, sizeof buf, "%s at 0x%08" PRIx32 ": word 0x%08" PRIx32 " (%s) in %s", what,
                  pc, word, disassemble(word, pc).c_str(), symbols_.describe(pc).c_str());
    message_ = buf;
    reason_ = reason;
    cpu_.stop = true;
    stopped_in_block_ = true;
  }

  Block* decode_block(uint32_t pc) {
    auto block = std::make_unique<Block>();
    block->start = pc;
    uint32_t a = pc;
    // Decoded into a scratch vector and copied at its final size: one allocation, no spare
    // capacity (a one-cycle flight run decodes most of its 4 000 blocks once).
    std::vector<DecodedOp>& ops = decode_scratch_;
    ops.clear();
    while (ops.size() < kMaxBlockOps) {
      DecodedOp op = decode(memory_.read32(a), a);
      op.timing = timing::pack(op.id);
      // With the model, a threaded run stops before each load and store that would not leave
      // the D-cache as it is, and before each instruction whose timing depends on an operand
      // (multiply early exit, dcbz): the run loop times it (loop()).
      if (model_) {
        op.thread =
            (op.timing & timing::packed::kSlow) ? thread_stop : threaded_semantics(op.id, true);
      }
      ops.push_back(op);
      a += 4;
      // Reading the time base ends a block too, so that it sees the model's exact cycle count.
      if (ends_block(op.id) || reads_time_base(op)) break;
    }
    block->ops.assign(ops.begin(), ops.end());
    // With the model, the run loop executes the last op itself (after handing back the
    // dispatch state); without it, the last op's final form ends the threaded run, or for a
    // branch enters the successor's (unless function profiling counts each block in the loop).
    DecodedOp& last = block->ops.back();
    last.thread = model_ ? thread_stop : threaded_final(last, !options_.profile_functions);
    if (model_) block->time_branch = timing::branch_timer(last);
    block->end = a;
    extend_code_range(pc, a);
    Block* raw = block.get();
    blocks_[pc] = std::move(block);
    ++blocks_decoded_;
    return raw;
  }

  // The span of decoded code grows to cover every block, so stores into it are noticed.
  void extend_code_range(uint32_t start, uint32_t end) {
    const uint64_t lo = cpu_.code_span ? std::min(cpu_.code_base, start) : start;
    const uint64_t hi =
        cpu_.code_span ? std::max<uint64_t>(uint64_t{cpu_.code_base} + cpu_.code_span, end) : end;
    cpu_.code_base = static_cast<uint32_t>(lo);
    cpu_.code_span = static_cast<uint32_t>(hi - lo);
    for (uint64_t page = start >> 12; page <= (uint64_t{end} - 1) >> 12; ++page) {
      code_pages_[page >> 3] |= static_cast<uint8_t>(1u << (page & 7));
    }
  }

  Block* find_block(uint32_t pc) {
    LookupSlot& slot = lookup_[(pc >> 2) & (kLookupSlots - 1)];
    if (slot.pc == pc) return slot.block;
    auto it = blocks_.find(pc);
    Block* b = it != blocks_.end() ? it->second.get() : decode_block(pc);
    slot = {pc, b};
    return b;
  }

  // Successor through the block's own two-entry link cache, then the lookup table.
  Block* next_block(Block* from, uint32_t pc) {
    if (Block* linked = from->linked(pc)) return linked;
    Block* b = find_block(pc);
    from->links[1] = from->links[0];
    from->links[0] = {pc, b};
    return b;
  }

  // icbi or a store into decoded code: everything decoded may be stale. Rare (static glibc never
  // writes its code).
  void flush_code() {
    if (options_.profile_functions) fold_profile();  // the counters live in the blocks
    blocks_.clear();
    lookup_.assign(kLookupSlots, {1, nullptr});
    if (model_) model_->forget_schedules();
    cpu_.code_flush = false;
    cpu_.code_base = cpu_.code_span = 0;
    std::fill(code_pages_.begin(), code_pages_.end(), 0);
  }

  // Profiling is a template parameter like tracing, so that without it the hot loop has not even
  // a test for it.
  template <bool kTiming, bool kTrace>
  void run_loop() {
    options_.profile_functions ? loop<kTiming, kTrace, true>() : loop<kTiming, kTrace, false>();
  }

  // Moves the blocks' profile counters into profile_ (and zeroes them, so nothing counts twice).
  void fold_profile() {
    for (auto& [pc, block] : blocks_) {
      profile_.add(*block, symbols_);
      block->executions = block->cycles = 0;
    }
  }

  // The hot loop. With timing, the model times each instruction just before it executes (one
  // pass: the second pass over the block and its captured inputs cost 5 % more host
  // instructions), with the dispatch state in locals that are handed back before the block's
  // last instruction runs: a system call or time-base read there sees the exact cycle count. A
  // fault before the last instruction leaves the block untimed, as when the model timed whole
  // blocks after their semantics (report_fault restores the data-miss counts). A block the model
  // has a schedule for (entered in a known state) runs its semantics with only a D-cache check
  // per load and store, and the schedule is replayed before its last instruction; a miss hands
  // the rest of the block to the per-instruction model (docs/timing-model.md).
  template <bool kTiming, bool kTrace, bool kProfile>
  void loop() {
    timing::TimingModel* const model = model_.get();
    Block* b = find_block(cpu_.pc);
    for (;;) {
      const uint64_t entered = kProfile ? cycles_now() : 0;
      const DecodedOp* ops = b->ops.data();
      const DecodedOp& last = b->ops.back();
      cpu_.next_pc = b->end;
      cpu_.instructions += (b->end - b->start) / 4;  // ops.size(), without the division by 40
      timing::TimingModel::Dispatch d{};
      const DecodedOp* op = ops;
      bool scheduled = false;  // the whole block timed by its schedule
      if (kTiming) {
        model->enter_block(*b);
        checkpoint_ = model->checkpoint();
        // A schedule's replay updates the model's own dispatch state; the full model times op
        // by op in the locals d.
        if (const auto* schedule = model->schedule_for(*b)) {
          uint64_t latencies = 0;  // of the block's multiplies (TimingModel::note_slow)
          if (kTrace) {
            for (; op != &last && model->hits_dcache(*op, cpu_); ++op) {
              if (op->timing & timing::packed::kSlow) model->note_slow(*op, cpu_, latencies);
              cpu_.fault_op = op;
              op->exec(cpu_, *op);
              trace(*op);
            }
          } else {
            // Threaded up to each load or store that is not an MRU hit and each multiply or
            // dcbz (decode_block), which runs here after the model has seen it.
            for (;;) {
              op = op->thread(cpu_, op);
              if (op == &last || !model->hits_dcache(*op, cpu_)) break;
              if (op->timing & timing::packed::kSlow) model->note_slow(*op, cpu_, latencies);
              cpu_.fault_op = op;
              op->exec(cpu_, *op);
              ++op;
            }
          }
          // op: the last instruction, or the first access that missed the D-cache.
          scheduled = op == &last && model->hits_dcache(last, cpu_);
          // (op - ops divides by sizeof(DecodedOp): only where it is needed)
          if (__builtin_expect(schedule->multiplies != 0, 0)) {
            schedule = &model->resolve(*schedule, *b, latencies, static_cast<size_t>(op - ops));
          }
          if (scheduled) {
            model->replay(*schedule);
          } else {
            d = model->dispatch_state();
            model->replay_prefix(*schedule, static_cast<size_t>(op - ops), d);
          }
        } else {
          d = model->dispatch_state();
        }
      }
      if (!kTiming && !kTrace) {
        // The whole block threaded, its last op in its final form, which may run successors
        // too (threaded_final): b is then the last block that ran.
        cpu_.block = b;
        ops->thread(cpu_, ops);
        b = cpu_.block;
      } else {
        if (!scheduled) {
          for (; op != &last; ++op) {
            if (kTiming) model->issue_next(d, *op, cpu_);
            cpu_.fault_op = op;  // for the fault report: one store, no branch
            op->exec(cpu_, *op);
            if (kTrace) trace(*op);
          }
          if (kTiming) {
            model->issue_next(d, last, cpu_);
            model->set_dispatch_state(d);
          }
        }
        cpu_.fault_op = &last;
        last.exec(cpu_, last);
        if (kTrace) trace(last);
      }
      if (kTiming && b->time_branch) b->time_branch(*model, *b, cpu_.next_pc != b->end);
      if (kProfile) {
        ++b->executions;
        b->cycles += cycles_now() - entered;  // includes a system call's kernel cycles
      }
      if (__builtin_expect(cpu_.stop, 0)) {
        if (stopped_in_block_) cpu_.instructions -= 1;  // the faulting instruction did not retire
        return;
      }
      if (__builtin_expect(cpu_.instructions >= cpu_.poll_at, 0) && poll_limits()) return;
      if (__builtin_expect(cpu_.code_flush, 0)) {
        flush_code();
        b = find_block(cpu_.next_pc);
      } else {
        b = next_block(b, cpu_.next_pc);
      }
      cpu_.pc = b->start;
    }
  }

  void trace(const DecodedOp& op) {
    std::fprintf(trace_, "%08" PRIx32 " %08" PRIx32 " %-8s", op.pc, op.w.raw, mnemonic(op.id));
    for (uint8_t r : op.use.dst) {
      if (r >= kGprBase && r < kGprBase + 32) {
        std::fprintf(trace_, " r%d=%08" PRIx32, r - kGprBase, cpu_.gpr[r - kGprBase]);
      } else if (r >= kFprBase && r < kFprBase + 32) {
        std::fprintf(trace_, " f%d=%016" PRIx64, r - kFprBase, cpu_.fpr[r - kFprBase]);
      } else if (r >= kCrBase && r < kCrBase + 8) {
        std::fprintf(trace_, " cr=%08" PRIx32, cpu_.cr);
      } else if (r == kLr) {
        std::fprintf(trace_, " lr=%08" PRIx32, cpu_.lr);
      } else if (r == kCtr) {
        std::fprintf(trace_, " ctr=%08" PRIx32, cpu_.ctr);
      } else if (r == kXer) {
        std::fprintf(trace_, " xer=%08" PRIx32, cpu_.xer());
      } else if (r == kFpscr) {
        std::fprintf(trace_, " fpscr=%08" PRIx32, cpu_.fpscr);
      }
    }
    std::fputc('\n', trace_);
  }

  static double process_cpu_seconds() {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
  }

  RunResult result(double host_seconds, double cpu_seconds) const {
    RunResult r;
    r.reason = reason_;
    r.message = message_;
    switch (reason_) {
      case StopReason::Fault:
        r.exit_status = 128 + SIGSEGV;
        break;
      case StopReason::Illegal:
        r.exit_status = 128 + SIGILL;
        break;
      case StopReason::Interrupted:
        r.exit_status = 128 + stop_signal_;
        break;
      default:
        r.exit_status = process_.exit_status();
    }
    RunStats& s = r.stats;
    s.instructions = cpu_.instructions;
    s.cycles = cycles_now();
    s.emulated_seconds = static_cast<double>(now_ns()) * 1e-9;
    s.host_seconds = host_seconds;
    s.host_cpu_seconds = cpu_seconds;
    s.mips_cpu = cpu_seconds > 0 ? static_cast<double>(cpu_.instructions) / cpu_seconds / 1e6 : 0;
    s.mips = host_seconds > 0 ? static_cast<double>(cpu_.instructions) / host_seconds / 1e6 : 0;
    s.realtime_factor = host_seconds > 0 ? s.emulated_seconds / host_seconds : 0;
    if (model_) {
      const timing::TimingStats& t = model_->stats();
      s.icache_misses = t.icache_misses;
      s.dcache_misses = t.dcache_misses;
      s.l2_misses = t.l2_misses;
      s.branches = t.branches;
      s.branch_mispredicts = t.branch_mispredicts;
      s.cache_flushes = t.cache_flushes;
    }
    s.blocks_decoded = blocks_decoded_;
    s.unimplemented_syscalls = process_.unimplemented_syscalls();
    for (const auto& [nr, n] : process_.unimplemented_by_number()) {
      s.unimplemented_syscall_numbers.emplace_back(nr, n);
    }
    s.timing = model_ != nullptr;
    s.profile = options_.profile.name;
    s.clock_hz = options_.profile.clock_hz;
    if (options_.profile_functions) {
      r.functions = profile_.table();
      r.blocks = profile_.blocks();
    }
    return r;
  }

  EmulatorOptions options_;
  GuestMemory memory_;
  Cpu cpu_;
  SymbolTable symbols_;
  LoadedProgram program_;
  LinuxProcess process_;
  std::unique_ptr<timing::TimingModel> model_;
  FunctionProfile profile_;
  std::unordered_map<uint32_t, std::unique_ptr<Block>> blocks_;
  std::vector<LookupSlot> lookup_;
  std::vector<DecodedOp> decode_scratch_;  // decode_block's
  std::vector<uint8_t> code_pages_;
  uint64_t blocks_decoded_ = 0;
  FILE* trace_ = nullptr;
  StopReason reason_ = StopReason::Exited;
  bool stopped_in_block_ = false;
  std::string message_;
  sigjmp_buf fault_jump_;
  uint32_t fault_addr_ = 0;
  timing::TimingModel::Checkpoint checkpoint_{};  // the model at the current block's entry
  int stop_signal_ = 0;
};

Emulator::Emulator(EmulatorOptions options) : impl_(std::make_unique<Impl>(std::move(options))) {}
Emulator::~Emulator() = default;
RunResult Emulator::run() {
  return impl_->run();
}

}  // namespace rp::emu
