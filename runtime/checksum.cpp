// The ROM's integrity trailer (formats/README.md, "Integrity trailer"): CRC-32C (Castagnoli,
// reflected polynomial 0x82F63B78) over every byte before the CRC field. CRC-32C rather than a
// 64-bit hash because a CRC provably detects every error burst up to 32 bits, so any single
// changed byte is refused, not just almost surely. The builder links this file too: one
// implementation writes and checks the trailer.
#include <stdint.h>
#include <string.h>

#include "checksum.h"
#include "error.h"
#include "isoquad.h"

namespace {

const uint32_t kPolynomial = 0x82F63B78u;
const unsigned char kMagic[4] = {'I', 'Q', 'C', 'K'};

// Slicing-by-8 tables: t[0] is the byte-at-a-time table, t[k][b] the CRC of byte b followed
// by k zero bytes. Computed at compile time (the runtime has no static initialisers).
struct Tables {
  uint32_t t[8][256];
};

constexpr Tables make_tables() {
  Tables r{};
  for (uint32_t i = 0; i < 256; ++i) {
    uint32_t c = i;
    for (int j = 0; j < 8; ++j) c = (c & 1) ? (c >> 1) ^ kPolynomial : c >> 1;
    r.t[0][i] = c;
  }
  for (int k = 1; k < 8; ++k)
    for (uint32_t i = 0; i < 256; ++i) r.t[k][i] = (r.t[k - 1][i] >> 8) ^ r.t[0][r.t[k - 1][i] & 0xff];
  return r;
}

constexpr Tables kTables = make_tables();

uint32_t crc_portable(uint32_t crc, const uint8_t* p, size_t size) {
  const auto& t = kTables.t;
  for (; size && ((uintptr_t)p & 7); --size) crc = t[0][(crc ^ *p++) & 0xff] ^ (crc >> 8);
  for (; size >= 8; size -= 8, p += 8) {
    uint64_t w;
    memcpy(&w, p, 8);  // little-endian host (open.cpp refuses others)
    w ^= crc;
    crc = t[7][w & 0xff] ^ t[6][(w >> 8) & 0xff] ^ t[5][(w >> 16) & 0xff] ^ t[4][(w >> 24) & 0xff] ^
          t[3][(w >> 32) & 0xff] ^ t[2][(w >> 40) & 0xff] ^ t[1][(w >> 48) & 0xff] ^ t[0][w >> 56];
  }
  for (; size; --size) crc = t[0][(crc ^ *p++) & 0xff] ^ (crc >> 8);
  return crc;
}

// x86-64 has a CRC-32C instruction (SSE4.2); picked at run time, the table loop elsewhere.
#if defined(__x86_64__) && defined(__GNUC__)
#define IQ_HAVE_CRC_INSTRUCTION 1
__attribute__((target("sse4.2"))) uint32_t crc_sse42(uint32_t crc, const uint8_t* p, size_t size) {
  for (; size && ((uintptr_t)p & 7); --size) crc = __builtin_ia32_crc32qi(crc, *p++);
  uint64_t c = crc;
  for (; size >= 8; size -= 8, p += 8) {
    uint64_t w;
    memcpy(&w, p, 8);
    c = __builtin_ia32_crc32di(c, w);
  }
  crc = (uint32_t)c;
  for (; size; --size) crc = __builtin_ia32_crc32qi(crc, *p++);
  return crc;
}
#endif

void put_le32(unsigned char* out, uint32_t v) {
  for (int i = 0; i < 4; ++i) out[i] = (unsigned char)(v >> (8 * i));
}

uint32_t get_le32(const unsigned char* in) {
  return (uint32_t)in[0] | (uint32_t)in[1] << 8 | (uint32_t)in[2] << 16 | (uint32_t)in[3] << 24;
}

}  // namespace

uint32_t iq_crc32c_portable(uint32_t crc, const void* data, size_t size) {
  return data ? ~crc_portable(~crc, (const uint8_t*)data, size) : crc;
}

bool iq_has_trailer(const uint8_t* data, size_t size) {
  return size >= IQ_TRAILER_SIZE && memcmp(data + size - IQ_TRAILER_SIZE, kMagic, 4) == 0;
}

iq_status iq_fail_no_trailer(iq_error* err) {
  return iq_fail(err, IQ_ERR_CHECKSUM,
                 "no integrity trailer: the file is truncated, or was written by an isoquad older "
                 "than 1.1 (no checksum); rebuild it with `isoquad rom`");
}

extern "C" {

IQ_API uint32_t iq_crc32c(uint32_t crc, const void* data, size_t size) {
  if (!data) return crc;
  const uint8_t* p = (const uint8_t*)data;
#ifdef IQ_HAVE_CRC_INSTRUCTION
  if (__builtin_cpu_supports("sse4.2")) return ~crc_sse42(~crc, p, size);
#endif
  return iq_crc32c_portable(crc, p, size);
}

IQ_API void iq_make_trailer(const void* body, size_t size, unsigned char trailer[IQ_TRAILER_SIZE]) {
  memcpy(trailer, kMagic, 4);
  put_le32(trailer + 4, iq_crc32c(iq_crc32c(0, body, size), kMagic, 4));
}

IQ_API iq_status iq_check_trailer(const void* data, size_t size, iq_error* err) {
  if (!data) return iq_fail(err, IQ_ERR_NULL, "iq_check_trailer: `data` is NULL");
  const unsigned char* p = (const unsigned char*)data;
  if (!iq_has_trailer(p, size)) return iq_fail_no_trailer(err);
  const uint32_t stored = get_le32(p + size - 4), computed = iq_crc32c(0, p, size - 4);
  if (stored != computed)
    return iq_fail(err, IQ_ERR_CHECKSUM,
                   "checksum mismatch (CRC-32C stored %08x, computed %08x): the file changed after "
                   "it was written; copy it again or rebuild it with `isoquad rom`",
                   stored, computed);
  return IQ_OK;
}

}  // extern "C"
