#include "emulator/os/elf_loader.hpp"

#include <elf.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>

namespace rp::emu {

namespace {

// ELF fields are big-endian in a PowerPC file; read them by offset into the raw image.
struct BigEndianImage {
  const std::vector<uint8_t>& bytes;
  const std::string& path;

  void need(uint64_t off, uint64_t len) const {
    if (off + len > bytes.size()) throw BadProgram(path + ": truncated ELF file");
  }
  uint16_t u16(uint64_t off) const {
    need(off, 2);
    return static_cast<uint16_t>(bytes[off] << 8 | bytes[off + 1]);
  }
  uint32_t u32(uint64_t off) const {
    need(off, 4);
    return uint32_t{bytes[off]} << 24 | uint32_t{bytes[off + 1]} << 16 |
           uint32_t{bytes[off + 2]} << 8 | bytes[off + 3];
  }
};

std::vector<uint8_t> read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw BadProgram(path + ": cannot open");
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void check_header(const std::vector<uint8_t>& b, const BigEndianImage& img,
                  const std::string& path) {
  if (b.size() < EI_NIDENT || std::memcmp(b.data(), ELFMAG, SELFMAG) != 0) {
    throw BadProgram(path + ": not an ELF file");
  }
  // e_machine sits at the same offset in every ELF class; read it in the file's own byte order
  // so that a host (x86-64) executable is named as such.
  const bool little = b[EI_DATA] == ELFDATA2LSB;
  img.need(18, 2);
  const uint16_t machine = little ? static_cast<uint16_t>(b[18] | b[19] << 8) : img.u16(18);
  if (machine != EM_PPC) {
    const std::string known = machine == EM_X86_64    ? " (x86-64)"
                              : machine == EM_PPC64   ? " (PowerPC 64)"
                              : machine == EM_AARCH64 ? " (AArch64)"
                                                      : "";
    throw BadProgram(path + ": ELF machine " + std::to_string(machine) + known +
                     ", not PowerPC (EM_PPC = 20); build it with powerpc-linux-gnu-gcc");
  }
  if (b[EI_CLASS] != ELFCLASS32) throw BadProgram(path + ": not a 32-bit ELF (ELFCLASS32 needed)");
  if (b[EI_DATA] != ELFDATA2MSB) throw BadProgram(path + ": not big-endian (ELFDATA2MSB needed)");
  if (img.u16(16) != ET_EXEC) {
    throw BadProgram(path + ": not a static executable (ET_EXEC); link with -static");
  }
}

void load_symbols(const BigEndianImage& img, SymbolTable& symbols) {
  const uint32_t shoff = img.u32(32);
  const uint16_t shentsize = img.u16(46), shnum = img.u16(48);
  for (uint32_t i = 0; i < shnum; ++i) {
    const uint64_t sh = shoff + uint64_t{i} * shentsize;
    if (img.u32(sh + 4) != SHT_SYMTAB) continue;
    const uint32_t off = img.u32(sh + 16), size = img.u32(sh + 20), link = img.u32(sh + 24);
    const uint64_t strsh = shoff + uint64_t{link} * shentsize;
    const uint32_t stroff = img.u32(strsh + 16), strsize = img.u32(strsh + 20);
    img.need(stroff, strsize);
    for (uint32_t s = 0; s + 16 <= size; s += 16) {
      const uint32_t name = img.u32(off + s), value = img.u32(off + s + 4),
                     len = img.u32(off + s + 8);
      const uint8_t type = img.bytes[off + s + 12] & 0xF;
      if ((type != STT_FUNC && type != STT_NOTYPE && type != STT_OBJECT) || value == 0 ||
          name >= strsize) {
        continue;
      }
      const char* str = reinterpret_cast<const char*>(img.bytes.data() + stroff + name);
      if (*str) symbols.add({value, len, std::string(str, strnlen(str, strsize - name))});
    }
  }
  symbols.finish();
}

}  // namespace

void SymbolTable::finish() {
  // Aliases share an address (sqrt, __sqrt, sqrtf64): the sized, then shortest, then
  // alphabetically first name comes first and names the address, so reports are deterministic.
  std::sort(symbols_.begin(), symbols_.end(), [](const Symbol& a, const Symbol& b) {
    if (a.addr != b.addr) return a.addr < b.addr;
    if ((a.size == 0) != (b.size == 0)) return a.size != 0;
    if (a.name.size() != b.name.size()) return a.name.size() < b.name.size();
    return a.name < b.name;
  });
}

const Symbol* SymbolTable::containing(uint32_t addr) const {
  auto it = std::upper_bound(symbols_.begin(), symbols_.end(), addr,
                             [](uint32_t a, const Symbol& s) { return a < s.addr; });
  if (it == symbols_.begin()) return nullptr;
  --it;
  while (it != symbols_.begin() && std::prev(it)->addr == it->addr) --it;  // the preferred alias
  // A zero-size symbol (assembly labels) covers up to the next symbol.
  if (it->size != 0 && addr >= it->addr + it->size) return nullptr;
  return &*it;
}

std::string SymbolTable::describe(uint32_t addr) const {
  const Symbol* s = containing(addr);
  if (!s) return "?";
  char off[16];
  std::snprintf(off, sizeof off, "+0x%x", addr - s->addr);
  return s->name + off;
}

const Symbol* SymbolTable::find(const std::string& name) const {
  for (const Symbol& s : symbols_) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

LoadedProgram load_elf(const std::string& path, GuestMemory& mem, SymbolTable* symbols) {
  const std::vector<uint8_t> bytes = read_file(path);
  const BigEndianImage img{bytes, path};
  check_header(bytes, img, path);

  LoadedProgram p;
  p.entry = img.u32(24);
  const uint32_t phoff = img.u32(28);
  p.phent = img.u16(42);
  p.phnum = img.u16(44);
  p.text_start = 0xFFFFFFFFu;
  constexpr uint64_t kMaxImageBytes = uint64_t{256} << 20;
  uint64_t loaded_bytes = 0;
  for (uint32_t i = 0; i < p.phnum; ++i) {
    const uint64_t ph = phoff + uint64_t{i} * p.phent;
    const uint32_t type = img.u32(ph), offset = img.u32(ph + 4), vaddr = img.u32(ph + 8),
                   filesz = img.u32(ph + 16), memsz = img.u32(ph + 20), flags = img.u32(ph + 24);
    if (type == PT_INTERP) throw BadProgram(path + ": dynamically linked; link with -static");
    if (type != PT_LOAD) continue;
    if (filesz > memsz) throw BadProgram(path + ": segment file size exceeds memory size");
    // The RAD750 computer has 256 MB of DRAM (FACTS §6): a program image beyond it cannot be the
    // flight's, and mapping and zero-filling it would take gigabytes of host memory (a fuzz
    // finding, tests/fuzz/findings/elf_timeout_*).
    loaded_bytes += memsz;
    if (uint64_t{vaddr} + memsz > (uint64_t{1} << 32) || loaded_bytes > kMaxImageBytes)
      throw BadProgram(path + ": loadable segments of " + std::to_string(loaded_bytes) +
                       " bytes exceed the RAD750's 256 MiB of memory (FACTS §6)");
    img.need(offset, filesz);
    mem.map(vaddr, memsz);
    mem.copy_in(vaddr, bytes.data() + offset, filesz);
    mem.fill(vaddr + filesz, 0, memsz - filesz);
    if (phoff >= offset && phoff < uint64_t{offset} + filesz)
      p.phdr_addr = vaddr + (phoff - offset);
    p.image_end = std::max(p.image_end, vaddr + memsz);
    if (flags & PF_X) {
      p.text_start = std::min(p.text_start, vaddr);
      p.text_end = std::max(p.text_end, vaddr + memsz);
    }
  }
  if (p.image_end == 0) throw BadProgram(path + ": no loadable segment");
  if (symbols) load_symbols(img, *symbols);
  return p;
}

}  // namespace rp::emu
