// The data of a viewer.html page, read back independently of io/viewer.cpp: the
// embedded JSON and its base64 columns.
#pragma once

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <bit>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace twolink::test::viewer {

// The page's data element, as io/viewer.cpp writes it.
inline constexpr std::string_view kDataOpen =
    R"(<script id="twolink-data" type="application/json">)";
// Base64 decoding written independently of the writer's encoder.
inline std::string from_base64(const std::string& text) {
  const std::string alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::uint32_t buffer = 0;
  int bits = 0;
  for (char c : text) {
    if (c == '=') break;
    const auto v = alphabet.find(c);
    EXPECT_NE(v, std::string::npos) << "not base64: " << c;
    buffer = buffer << 6U | static_cast<std::uint32_t>(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<char>((buffer >> bits) & 0xffU));
    }
  }
  return out;
}

// A column's values, read back from little-endian bytes.
inline std::vector<double> decode(const nlohmann::json& column) {
  const std::string bytes = from_base64(column.at("base64").get<std::string>());
  const bool f64 = column.at("dtype") == "float64";
  const std::size_t size = f64 ? 8 : 4;
  EXPECT_EQ(bytes.size() % size, 0u);
  std::vector<double> values;
  for (std::size_t i = 0; i + size <= bytes.size(); i += size) {
    std::uint64_t bits = 0;
    for (std::size_t k = 0; k < size; ++k)
      bits |= static_cast<std::uint64_t>(static_cast<unsigned char>(bytes[i + k])) << (8 * k);
    values.push_back(f64 ? std::bit_cast<double>(bits)
                         : std::bit_cast<float>(static_cast<std::uint32_t>(bits)));
  }
  return values;
}

inline nlohmann::json embedded_data(const std::string& html) {
  const auto open = html.find(kDataOpen);
  EXPECT_NE(open, std::string::npos);
  const auto from = open + kDataOpen.size();
  const auto close = html.find("</script>", from);
  EXPECT_NE(close, std::string::npos);
  return nlohmann::json::parse(html.substr(from, close - from));
}

}  // namespace twolink::test::viewer
