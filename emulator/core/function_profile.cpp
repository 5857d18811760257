#include "emulator/core/function_profile.hpp"

#include <cxxabi.h>

#include <algorithm>
#include <cinttypes>
#include <cstdio>
#include <cstdlib>

namespace rp::emu {

namespace {

constexpr uint32_t kNoSymbolKey = 1;  // odd: never a symbol's (instruction) address

// The guest is Itanium-ABI C++ like the host, so the host's demangler reads its names.
std::string demangle(const std::string& name) {
  int status = 0;
  char* out = abi::__cxa_demangle(name.c_str(), nullptr, nullptr, &status);
  if (status != 0 || !out) return name;
  std::string s = out;
  std::free(out);
  return s;
}

double percent(uint64_t part, uint64_t whole) {
  return whole ? 100.0 * static_cast<double>(part) / static_cast<double>(whole) : 0.0;
}

}  // namespace

FunctionCost& FunctionProfile::entry(const Symbol* symbol) {
  const uint32_t key = symbol ? symbol->addr : kNoSymbolKey;
  auto [it, inserted] = by_addr_.try_emplace(key);
  if (inserted) {
    it->second.addr = symbol ? symbol->addr : 0;
    it->second.name = symbol ? demangle(symbol->name) : "?";
  }
  return it->second;
}

void FunctionProfile::add(const Block& block, const SymbolTable& symbols) {
  if (block.executions == 0) return;
  BlockCost& b = blocks_[block.start];
  if (b.executions == 0) {
    b.start = block.start;
    b.size = static_cast<uint32_t>(block.ops.size());
    b.where = symbols.describe(block.start);
  }
  b.executions += block.executions;
  b.cycles += block.cycles;
  const Symbol* first = symbols.containing(block.start);
  FunctionCost& head = entry(first);
  head.cycles += block.cycles;
  if (first && first->addr == block.start) head.calls += block.executions;
  // Instructions go to their own symbol; nearly always the block's first one.
  const Symbol* current = first;
  FunctionCost* cost = &head;
  for (const DecodedOp& op : block.ops) {
    const Symbol* s = symbols.containing(op.pc);
    if (s != current) {
      current = s;
      cost = &entry(s);
    }
    cost->instructions += block.executions;
  }
}

std::vector<FunctionCost> FunctionProfile::table() const {
  std::vector<FunctionCost> rows;
  rows.reserve(by_addr_.size());
  for (const auto& [addr, cost] : by_addr_) rows.push_back(cost);
  std::sort(rows.begin(), rows.end(), [](const FunctionCost& a, const FunctionCost& b) {
    if (a.instructions != b.instructions) return a.instructions > b.instructions;
    if (a.cycles != b.cycles) return a.cycles > b.cycles;
    if (a.name != b.name) return a.name < b.name;
    return a.addr < b.addr;
  });
  return rows;
}

std::vector<BlockCost> FunctionProfile::blocks() const {
  std::vector<BlockCost> rows;
  rows.reserve(blocks_.size());
  for (const auto& [start, cost] : blocks_) rows.push_back(cost);
  return rows;
}

std::string format_block_profile(const std::vector<BlockCost>& blocks, const std::string& program,
                                 const std::string& profile) {
  std::string out = "# roverpil emu block profile: " + program + " (timing " + profile + ")\n";
  out += "address\tsize\texecutions\tinstructions\tcycles\twhere\n";
  char line[160];
  for (const BlockCost& b : blocks) {
    std::snprintf(line, sizeof line,
                  "%08" PRIx32 "\t%" PRIu32 "\t%" PRIu64 "\t%" PRIu64 "\t%" PRIu64 "\t", b.start,
                  b.size, b.executions, b.executions * b.size, b.cycles);
    out += line + b.where + "\n";
  }
  return out;
}

std::string format_function_profile(const std::vector<FunctionCost>& table,
                                    const std::string& program, const std::string& profile) {
  uint64_t instructions = 0, cycles = 0;
  for (const FunctionCost& f : table) {
    instructions += f.instructions;
    cycles += f.cycles;
  }
  std::string out = "# roverpil emu function profile: " + program + " (timing " + profile + ")\n";
  char line[256];
  std::snprintf(line, sizeof line,
                "# total instructions %" PRIu64 ", cycles %" PRIu64 ", functions %zu\n",
                instructions, cycles, table.size());
  out += line;
  out += "instructions\tinsn_pct\tcycles\tcycle_pct\tcpi\tcalls\taddress\tfunction\n";
  for (const FunctionCost& f : table) {
    const double cpi = f.instructions ? static_cast<double>(f.cycles) / f.instructions : 0.0;
    std::snprintf(line, sizeof line,
                  "%" PRIu64 "\t%.2f\t%" PRIu64 "\t%.2f\t%.3f\t%" PRIu64 "\t%08" PRIx32 "\t",
                  f.instructions, percent(f.instructions, instructions), f.cycles,
                  percent(f.cycles, cycles), cpi, f.calls, f.addr);
    out += line + f.name + "\n";  // names may be long (templates): not through the buffer
  }
  return out;
}

}  // namespace rp::emu
