// Hex text (cosim/core/hex_text.hpp), the form of a state blob and of a record batch's entries.
#include "cosim/core/hex_text.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace cosim {
namespace {

TEST(HexText, EveryByteComesBackAndUpperCaseIsRead) {
  std::vector<std::uint8_t> all(256);
  for (int i = 0; i < 256; ++i) all[i] = static_cast<std::uint8_t>(i);
  std::string hex = "kept";
  append_hex(hex, all.data(), all.size());
  ASSERT_EQ(hex.size(), 4U + 512U);
  EXPECT_EQ(hex.substr(0, 10), "kept000102");
  EXPECT_EQ(hex.substr(hex.size() - 4), "feff");
  EXPECT_EQ(bytes_of_hex(hex.substr(4), "t"), all);
  EXPECT_EQ(bytes_of_hex("ABcdEF09", "t"), (std::vector<std::uint8_t>{0xab, 0xcd, 0xef, 0x09}));
  EXPECT_TRUE(bytes_of_hex("", "t").empty());
}

TEST(HexText, AnOddLengthOrACharacterThatIsNoHexDigitIsRefused) {
  EXPECT_THROW(bytes_of_hex("abc", "t"), std::invalid_argument);
  // Each neighbour of a digit range, a space, a NUL and a byte above 127, anywhere in the text.
  for (const char c : {'/', ':', '@', 'G', '`', 'g', ' ', '\0', static_cast<char>(0xe9)}) {
    for (const std::size_t at : {0U, 1U, 6U, 7U}) {
      std::string text = "0a1b2c3d";
      text[at] = c;
      try {
        bytes_of_hex(text, "state blob");
        ADD_FAILURE() << "accepted character " << static_cast<int>(c) << " at " << at;
      } catch (const std::invalid_argument& e) {
        EXPECT_EQ(std::string(e.what()), "state blob: not hex text");
      }
    }
  }
}

}  // namespace
}  // namespace cosim
