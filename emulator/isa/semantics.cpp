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

// Only loads, stores and cache operations can fault on a guest address.
constexpr bool accesses_memory(Operands shape) {
  switch (shape) {
    case Operands::LdD:
    case Operands::LdDU:
    case Operands::LdX:
    case Operands::LdXU:
    case Operands::StD:
    case Operands::StDU:
    case Operands::StX:
    case Operands::StXU:
    case Operands::Lmw:
    case Operands::Stmw:
    case Operands::LdString:
    case Operands::StString:
    case Operands::CacheOp:
    case Operands::FLdD:
    case Operands::FLdDU:
    case Operands::FLdX:
    case Operands::FLdXU:
    case Operands::FStD:
    case Operands::FStDU:
    case Operands::FStX:
    case Operands::FStXU:
      return true;
    default:
      return false;
  }
}

template <Handler kExec, bool kAccessesMemory>
const DecodedOp* threaded(Cpu& c, const DecodedOp* op) {
  if (kAccessesMemory) c.fault_op = op;
  kExec(c, *op);
  ++op;
  return op->thread(c, op);  // a sibling call: compiled as a jump
}

constexpr ThreadedHandler kThreaded[] = {
#define X(id, mnem, primary, xo, form, opnd) \
  threaded<exec_##id, accesses_memory(Operands::opnd)>,
#include "emulator/isa/insn_list.def"
#undef X
    threaded<exec_unimplemented, false>,
};
static_assert(sizeof kThreaded / sizeof kThreaded[0] == kInsnCount, "one form per Insn");

}  // namespace

ThreadedHandler threaded_semantics(Insn id) {
  return kThreaded[static_cast<int>(id)];
}

const DecodedOp* thread_stop(Cpu&, const DecodedOp* op) {
  return op;
}

}  // namespace rp::emu
