// The pieces `jcfc serve --lan` decides with: the token, its comparison, the address, and the
// frame time a page posts (every bound of its body).
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "serve/access_token.h"
#include "serve/device_frame_time.h"
#include "serve/lan_address.h"

namespace {

using namespace jcf::serve;

TEST(AccessToken, Is128RandomBitsInHexNewEachTime) {
  std::set<std::string> seen;
  for (int i = 0; i < 64; ++i) {
    std::string error;
    const std::string token = newAccessToken(error);
    ASSERT_TRUE(error.empty()) << error;
    ASSERT_EQ(token.size(), 2 * kAccessTokenBytes);
    EXPECT_EQ(token.find_first_not_of("0123456789abcdef"), std::string::npos) << token;
    seen.insert(token);
  }
  EXPECT_EQ(seen.size(), 64u);
}

TEST(AccessToken, ComparisonIsExact) {
  const std::string token = "0123456789abcdef0123456789abcdef";
  EXPECT_TRUE(constantTimeEquals(token, token));
  EXPECT_FALSE(constantTimeEquals("", token));
  EXPECT_FALSE(constantTimeEquals(token.substr(0, 31), token));
  EXPECT_FALSE(constantTimeEquals(token + "0", token));
  EXPECT_FALSE(constantTimeEquals("1123456789abcdef0123456789abcdef", token));
  EXPECT_FALSE(constantTimeEquals("0123456789abcdef0123456789abcdeF", token));
  // A guess padded with NULs past the secret's length is not the secret.
  EXPECT_FALSE(constantTimeEquals(std::string(token) + std::string(1, '\0'), token));
}

TEST(AccessToken, OnlyTheFirstPathSegmentCarriesIt) {
  const std::string t = "0123456789abcdef0123456789abcdef";
  EXPECT_TRUE(pathCarriesToken("/" + t, t));
  EXPECT_TRUE(pathCarriesToken("/" + t + "/", t));
  EXPECT_TRUE(pathCarriesToken("/" + t + "/session.json", t));
  EXPECT_FALSE(pathCarriesToken("", t));
  EXPECT_FALSE(pathCarriesToken("/", t));
  EXPECT_FALSE(pathCarriesToken(t + "/", t));
  EXPECT_FALSE(pathCarriesToken("//" + t + "/", t));
  EXPECT_FALSE(pathCarriesToken("/a/" + t + "/", t));
  EXPECT_FALSE(pathCarriesToken("/" + t + "x/", t));
  EXPECT_FALSE(pathCarriesToken("/" + t.substr(1) + "/", t));
}

TEST(LanAddress, Ipv4Only) {
  EXPECT_TRUE(isIpv4Address("10.77.0.1"));
  EXPECT_TRUE(isIpv4Address("192.168.1.20"));
  EXPECT_FALSE(isIpv4Address("::1"));
  EXPECT_FALSE(isIpv4Address("localhost"));
  EXPECT_FALSE(isIpv4Address("10.77.0.1:80"));
  EXPECT_FALSE(isIpv4Address("256.1.1.1"));
}

const char* kGood =
    R"({"config":1,"bundleVersion":3,"renderer":"Mali-G57","width":1080,"height":2200,)"
    R"("method":"raf-interval","frames":30,"frameMs":16.7})";

TEST(DeviceFrameTime, ReadsAWellFormedBody) {
  auto parsed = parseDeviceFrameTime(kGood, 2);
  ASSERT_TRUE(std::holds_alternative<DeviceFrameTime>(parsed)) << std::get<std::string>(parsed);
  const DeviceFrameTime& d = std::get<DeviceFrameTime>(parsed);
  EXPECT_EQ(d.config, 1u);
  EXPECT_EQ(d.bundleVersion, 3u);
  EXPECT_EQ(d.width, 1080);
  EXPECT_EQ(d.frames, 30);
  EXPECT_NEAR(d.fps(), 59.9, 0.1);
  const BudgetEstimate budget{"a.json", std::string(64, 'f'), "mid-range", 1920, 1080, 36.4};
  EXPECT_EQ(comparisonLine(d, budget),
            "budget: 36 fps on mid-range (1920x1080); this device: 59.9 fps (16.7 ms, between "
            "frames, requestAnimationFrame: at most the display's rate, median of 30 frames) at "
            "1080x2200, Mali-G57");
  const std::string line = recordLine(d, budget, "2026-12-22T00:00:00Z");
  EXPECT_EQ(line.find('\n'), std::string::npos);
  EXPECT_NE(line.find(R"("size":[1080,2200])"), std::string::npos) << line;
}

TEST(DeviceFrameTime, RefusesEveryOutOfBoundsField) {
  const std::string good = kGood;
  const std::string bodies[] = {
      "",
      "null",
      "[]",
      "{",
      R"({"config":1})",
      std::string(good).replace(good.find("\"config\":1"), 10, "\"config\":2"),
      std::string(good).replace(good.find("\"config\":1"), 10, "\"config\":-1"),
      std::string(good).replace(good.find("\"bundleVersion\":3"), 17, "\"bundleVersion\":0"),
      std::string(good).replace(good.find("1080"), 4, "0"),
      std::string(good).replace(good.find("2200"), 4, "8193"),
      std::string(good).replace(good.find("\"frames\":30"), 11, "\"frames\":0"),
      std::string(good).replace(good.find("16.7"), 4, "0"),
      std::string(good).replace(good.find("16.7"), 4, "60001"),
      std::string(good).replace(good.find("16.7"), 4, "\"16\""),
      std::string(good).replace(good.find("raf-interval"), 12, "stopwatch"),
      std::string(good).replace(good.find("\"Mali-G57\""), 10, "7"),
      std::string(good).replace(good.find("16.7"), 4, "1e999"),
  };
  for (const std::string& body : bodies) {
    auto parsed = parseDeviceFrameTime(body, 2);
    EXPECT_TRUE(std::holds_alternative<std::string>(parsed)) << body;
  }
}

TEST(DeviceFrameTime, TheRendererReachesTheTerminalPrintableAndShort) {
  std::string body = kGood;
  body.replace(body.find("Mali-G57"), 8, std::string("G\\u001b[2J\\u0007") + std::string(500, 'x'));
  auto parsed = parseDeviceFrameTime(body, 2);
  ASSERT_TRUE(std::holds_alternative<DeviceFrameTime>(parsed));
  const std::string& renderer = std::get<DeviceFrameTime>(parsed).renderer;
  EXPECT_EQ(renderer.substr(0, 6), "G?[2J?");
  EXPECT_EQ(renderer.size(), 200u);
}

}  // namespace
