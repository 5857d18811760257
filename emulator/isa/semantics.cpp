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
template <bool kToLr>
struct FinalBc {
  template <int kCr, int kCtr, bool kLk>
  static ThreadedHandler get() {
    return threaded_last<exec_bc_fixed<kToLr, kCr, kCtr, kLk>, Access::None>;
  }
};
}  // namespace

ThreadedHandler threaded_final(const DecodedOp& op) {
  if (op.id == Insn::bc) return bc_pick<FinalBc<false>>(op.rt, op.w.lk());
  if (op.id == Insn::bclr) return bc_pick<FinalBc<true>>(op.rt, op.w.lk());
  return kFinalForms[static_cast<int>(op.id)];
}

const DecodedOp* thread_stop(Cpu&, const DecodedOp* op) {
  return op;
}

}  // namespace rp::emu
