// The integrity trailer: CRC-32C as specified, every changed byte of a ROM refused (payload,
// FlatBuffers structure, the CRC itself and the marker), files without a trailer refused with a
// rebuild hint, and skip_checksum for callers who verified the bytes themselves.
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <string>

#include "checksum.h"  // runtime/: the portable CRC, used where the CPU has no CRC instruction
#include "support/families.h"
#include "support/open_rom.h"

using namespace isoquad::test;

namespace {

// The definition, one bit at a time (reflected, polynomial 0x82F63B78, pre/post inverted).
uint32_t crc32cBitwise(const uint8_t* p, size_t n) {
  uint32_t c = 0xFFFFFFFFu;
  for (size_t i = 0; i < n; ++i) {
    c ^= p[i];
    for (int k = 0; k < 8; ++k) c = (c & 1) ? (c >> 1) ^ 0x82F63B78u : c >> 1;
  }
  return ~c;
}

iq_status openStatus(const std::vector<uint8_t>& bytes, const iq_open_options* o, iq_error* err) {
  iq_model* m = nullptr;
  iq_status s = iq_open_memory(bytes.data(), bytes.size(), o, &m, err);
  iq_close(m);
  return s;
}

}  // namespace

TEST(RuntimeIntegrity, Crc32cMatchesTheDefinitionAtEveryLengthAndAlignment) {
  EXPECT_EQ(iq_crc32c(0, "123456789", 9), 0xE3069283u);  // the standard check value
  std::vector<uint8_t> data(300);
  std::mt19937 rng(7);
  for (auto& b : data) b = uint8_t(rng());
  for (size_t offset = 0; offset < 9; ++offset)
    for (size_t n = 0; n + offset <= data.size(); n += 7) {
      ASSERT_EQ(iq_crc32c(0, data.data() + offset, n), crc32cBitwise(data.data() + offset, n));
      ASSERT_EQ(iq_crc32c_portable(0, data.data() + offset, n), crc32cBitwise(data.data() + offset, n));
      // Continuing from a partial CRC gives the CRC of the whole.
      const size_t cut = n / 3;
      ASSERT_EQ(iq_crc32c(iq_crc32c(0, data.data() + offset, cut), data.data() + offset + cut, n - cut),
                crc32cBitwise(data.data() + offset, n));
    }
}

TEST(RuntimeIntegrity, HardwareAndTableCrcAgreeOnAMegabyte) {
  std::vector<uint8_t> data(1 << 20);
  std::mt19937 rng(11);
  for (auto& b : data) b = uint8_t(rng());
  EXPECT_EQ(iq_crc32c(0, data.data(), data.size()), iq_crc32c_portable(0, data.data(), data.size()));
}

TEST(RuntimeIntegrity, EveryChangedByteOfARomIsRefused) {
  const auto bytes = serializeRom(cylinderRom());
  ASSERT_EQ(openStatus(bytes, nullptr, nullptr), IQ_OK);
  for (size_t i = 0; i < bytes.size(); ++i)
    for (uint8_t flip : {uint8_t(0x01), uint8_t(0x80), uint8_t(0xFF)}) {
      auto bad = bytes;
      bad[i] ^= flip;
      iq_error err;
      const iq_status s = openStatus(bad, nullptr, &err);
      // Bytes 4..7 are the file identifier, checked first; everything else fails the CRC.
      ASSERT_EQ(s, i >= 4 && i < 8 ? IQ_ERR_FORMAT : IQ_ERR_CHECKSUM)
          << "byte " << i << " of " << bytes.size() << " xor " << int(flip) << ": " << err.message;
    }
}

TEST(RuntimeIntegrity, AFileWithoutTrailerSaysItIsOldAndHowToRebuild) {
  auto bytes = serializeRom(cylinderRom());
  bytes.resize(bytes.size() - IQ_TRAILER_SIZE);  // what builds before 1.1 wrote
  iq_error err;
  EXPECT_EQ(openStatus(bytes, nullptr, &err), IQ_ERR_CHECKSUM);
  EXPECT_NE(std::strstr(err.message, "no integrity trailer"), nullptr) << err.message;
  EXPECT_NE(std::strstr(err.message, "older than 1.1"), nullptr) << err.message;
  EXPECT_NE(std::strstr(err.message, "isoquad rom"), nullptr) << err.message;
  iq_open_options skip = {};
  skip.skip_checksum = 1;  // skipping the CRC does not make the trailer optional
  EXPECT_EQ(openStatus(bytes, &skip, &err), IQ_ERR_CHECKSUM);
}

TEST(RuntimeIntegrity, MismatchNamesBothChecksumsAndAFileOpenNamesThePath) {
  auto bytes = serializeRom(cylinderRom());
  bytes[bytes.size() / 2] ^= 0x10;
  iq_error err;
  EXPECT_EQ(openStatus(bytes, nullptr, &err), IQ_ERR_CHECKSUM);
  EXPECT_NE(std::strstr(err.message, "checksum mismatch (CRC-32C stored"), nullptr) << err.message;
  const std::string path = std::string(ISOQUAD_TEST_OUT) + "/runtime/corrupt.iqrom";
  ASSERT_TRUE(writeFile(path, bytes));
  iq_model* m = nullptr;
  EXPECT_EQ(iq_open_file(path.c_str(), nullptr, &m, &err), IQ_ERR_CHECKSUM);
  EXPECT_EQ(m, nullptr);
  EXPECT_EQ(std::string(err.message).rfind(path + ": checksum mismatch", 0), 0u) << err.message;
}

TEST(RuntimeIntegrity, SkipChecksumOpensBytesTheCallerVouchesFor) {
  auto bytes = serializeRom(cylinderRom());
  auto good = openBytes(bytes);
  ASSERT_TRUE(good);
  // The model's FlatBuffer is the file minus the trailer.
  size_t size = 0;
  EXPECT_NE(iq_model_bytes(good.get(), &size), nullptr);
  EXPECT_EQ(size, bytes.size() - IQ_TRAILER_SIZE);
  // A change the CRC catches but the structural checks cannot (the last trailer byte) opens
  // with skip_checksum, and evaluates like the original.
  bytes.back() ^= 0x5A;
  iq_open_options skip = {};
  skip.skip_checksum = 1;
  iq_model* m = nullptr;
  ASSERT_EQ(iq_open_memory(bytes.data(), bytes.size(), &skip, &m, nullptr), IQ_OK);
  EXPECT_EQ(evalAt(m, {1.5, 2}), evalAt(good.get(), {1.5, 2}));
  iq_close(m);
  EXPECT_EQ(openStatus(bytes, nullptr, nullptr), IQ_ERR_CHECKSUM);
}

TEST(RuntimeIntegrity, TrailerIsCheckedByTheSameFunctionWritersUse) {
  auto bytes = serializeRom(twistRom());
  iq_error err;
  EXPECT_EQ(iq_check_trailer(bytes.data(), bytes.size(), &err), IQ_OK);
  unsigned char again[IQ_TRAILER_SIZE];
  iq_make_trailer(bytes.data(), bytes.size() - IQ_TRAILER_SIZE, again);
  EXPECT_EQ(std::memcmp(again, bytes.data() + bytes.size() - IQ_TRAILER_SIZE, IQ_TRAILER_SIZE), 0);
  EXPECT_EQ(std::memcmp(again, "IQCK", 4), 0);
  EXPECT_EQ(iq_check_trailer(bytes.data(), 3, &err), IQ_ERR_CHECKSUM);
  EXPECT_EQ(iq_check_trailer(nullptr, 0, &err), IQ_ERR_NULL);
}
