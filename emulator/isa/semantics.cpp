// The semantics handlers (one file per instruction class) compiled as one unit with their
// threaded forms, so that each threaded form inlines its handler: the handler's body, one
// pointer increment and an indirect jump to the next op's threaded form, instead of a loop's
// indirect call and return per instruction. What each instruction does stays in its sem_*.cpp.
#include "emulator/isa/sem_branch.cpp"
#include "emulator/isa/sem_fp.cpp"
#include "emulator/isa/sem_integer.cpp"
#include "emulator/isa/sem_loadstore.cpp"
#include "emulator/isa/sem_system.cpp"

namespace rp::emu {

namespace {

// What an instruction does with memory: only loads, stores and cache operations can fault on a
// guest address; single loads and stores (not multiple, string or cache operations) can pass
// Cpu::access_filter.
enum class Access { None, Load, Store, Other };
constexpr Access access_of(Operands shape) {
  switch (shape) {
    case Operands::LdD:
    case Operands::LdDU:
    case Operands::LdX:
    case Operands::LdXU:
    case Operands::FLdD:
    case Operands::FLdDU:
    case Operands::FLdX:
    case Operands::FLdXU:
      return Access::Load;
    case Operands::StD:
    case Operands::StDU:
    case Operands::StX:
    case Operands::StXU:
    case Operands::FStD:
    case Operands::FStDU:
    case Operands::FStX:
    case Operands::FStXU:
      return Access::Store;
    case Operands::Lmw:
    case Operands::Stmw:
    case Operands::LdString:
    case Operands::StString:
    case Operands::CacheOp:
      return Access::Other;
    default:
      return Access::None;
  }
}

// flatten: the handler is inlined (GCC's -O2 limits would leave the larger ones as calls).
template <Handler kExec, Access kAccess, bool kFiltered>
__attribute__((flatten)) const DecodedOp* threaded(Cpu& c, const DecodedOp* op) {
  if (kFiltered && (kAccess == Access::Load || kAccess == Access::Store) &&
      !c.access_filter.passes(op->effective_address(c), kAccess == Access::Store)) {
    return op;  // the run loop times this access
  }
  if (kAccess != Access::None) c.fault_op = op;
  kExec(c, *op);
  ++op;
  return op->thread(c, op);  // a sibling call: compiled as a jump
}

// The form of a block's last op without the model: runs it and returns the op after it.
template <Handler kExec, Access kAccess>
__attribute__((flatten)) const DecodedOp* threaded_last(Cpu& c, const DecodedOp* op) {
  if (kAccess != Access::None) c.fault_op = op;
  kExec(c, *op);
  return op + 1;
}

// Without the model, the form of a block-ending branch when blocks chain: runs the branch and,
// when its successor is in the block's link cache and the run loop has nothing to do at this
// boundary (no stop or code flush pending, no poll due), does the loop's per-block bookkeeping
// itself (Cpu::block, pc, next_pc, instructions) and enters the successor's threaded run, a
// sibling call like the others. Otherwise it returns the op after it, as threaded_last does, and
// the run loop goes on from Cpu::block. At most Cpu::poll_at's interval (4096 instructions) runs
// before the loop polls, so the chain is bounded even where the calls are not compiled as jumps.
template <Handler kExec>
__attribute__((flatten)) const DecodedOp* threaded_chained(Cpu& c, const DecodedOp* op) {
  kExec(c, *op);
  if (__builtin_expect(c.stop | c.code_flush, 0) || c.instructions >= c.poll_at) return op + 1;
  Block* next = c.block->linked(c.next_pc);
  if (!next) return op + 1;
  c.block = next;
  c.pc = next->start;
  c.next_pc = next->end;
  c.instructions += (next->end - next->start) / 4;
  const DecodedOp* first = next->ops.data();
  return first->thread(c, first);
}

constexpr ThreadedHandler kFinalForms[] = {
#define X(id, mnem, primary, xo, form, opnd) threaded_last<exec_##id, access_of(Operands::opnd)>,
#include "emulator/isa/insn_list.def"
#undef X
    threaded_last<exec_unimplemented, Access::None>,
};
static_assert(sizeof kFinalForms / sizeof kFinalForms[0] == kInsnCount, "one form per Insn");

template <bool kFiltered>
struct ThreadedTable {
  static constexpr ThreadedHandler forms[] = {
#define X(id, mnem, primary, xo, form, opnd) \
  threaded<exec_##id, access_of(Operands::opnd), kFiltered>,
#include "emulator/isa/insn_list.def"
#undef X
      threaded<exec_unimplemented, Access::None, kFiltered>,
  };
  static_assert(sizeof forms / sizeof forms[0] == kInsnCount, "one form per Insn");
};

}  // namespace

ThreadedHandler threaded_semantics(Insn id, bool filtered) {
  const int i = static_cast<int>(id);
  return filtered ? ThreadedTable<true>::forms[i] : ThreadedTable<false>::forms[i];
}

bool filters_access(Insn id) {
  const Access a = access_of(spec(id).operands);
  return a == Access::Load || a == Access::Store;
}

namespace {
template <bool kToLr, bool kChained>
struct FinalBc {
  template <int kCr, int kCtr, bool kLk>
  static ThreadedHandler get() {
    constexpr Handler exec = exec_bc_fixed<kToLr, kCr, kCtr, kLk>;
    return kChained ? threaded_chained<exec> : threaded_last<exec, Access::None>;
  }
};
}  // namespace

ThreadedHandler threaded_final(const DecodedOp& op, bool chained) {
  switch (op.id) {
    case Insn::bc:
      return chained ? bc_pick<FinalBc<false, true>>(op.rt, op.w.lk())
                     : bc_pick<FinalBc<false, false>>(op.rt, op.w.lk());
    case Insn::bclr:
      return chained ? bc_pick<FinalBc<true, true>>(op.rt, op.w.lk())
                     : bc_pick<FinalBc<true, false>>(op.rt, op.w.lk());
    case Insn::b:
      if (chained) return threaded_chained<exec_b>;
      break;
    case Insn::bcctr:
      if (chained) return threaded_chained<exec_bcctr>;
      break;
    default:
      break;
  }
  return kFinalForms[static_cast<int>(op.id)];
}

const DecodedOp* thread_stop(Cpu&, const DecodedOp* op) {
  return op;
}

}  // namespace rp::emu
