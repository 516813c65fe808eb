// Unit tests of injury/isomme.cpp on generated ISO-MME folders.
#include "injury/isomme.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "engine/core/error.h"
#include "tests/injury/isomme_writer.h"
#include "tests/test_tmpdir.h"

namespace ped::injury {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;
namespace fs = std::filesystem;

TEST(IsoMme, ReadsChannelsHeadersAndTime) {
  const ped::test::TempDir tmp;
  const std::string dir = testing::write_isomme(
      tmp / "read", "T001",
      {{"10HEAD0000PAACXA", "Head X", "m/s**2", 1e-4, -0.002, {0.0, 1.5, -2.25, 3e3}},
       {"10HEAD0000PAACYA", "Head Y", "g", 1e-4, -0.002, {1, 2, 3, 4}}});
  const MmeTest t = read_isomme(dir);
  EXPECT_EQ(t.info.at("Type of the test"), "Pedestrian");
  ASSERT_EQ(t.channels.size(), 2u);
  const MmeChannel& x = t.channel("10HEAD0000PAACXA");
  EXPECT_EQ(x.name, "Head X");
  EXPECT_EQ(x.unit, "m/s**2");
  EXPECT_EQ(x.number, 1u);
  EXPECT_EQ(x.values, (std::vector<double>{0.0, 1.5, -2.25, 3e3}));
  EXPECT_EQ(x.filter_class(), 'A');
  EXPECT_EQ(isomme_filter_class_hz(x.filter_class()), 1000);
  const auto tx = x.time();
  EXPECT_NEAR(tx[0], -0.002, 1e-15);
  EXPECT_NEAR(tx[3], -0.0017, 1e-15);
  EXPECT_EQ(&t.channel("Head Y"), &t.channels[1]);  // by name
  EXPECT_EQ(t.match("??HEAD??????AC?A").size(), 2u);
  EXPECT_EQ(t.match("??head??????acya").size(), 1u);
  EXPECT_TRUE(t.match("??HEAD????????AC?A").empty());  // 18 characters: matches nothing
  // The .mme file itself works as the path too.
  EXPECT_EQ(read_isomme(dir + "/T001.mme").channels.size(), 2u);
  EXPECT_TRUE(is_isomme_path(dir));
  EXPECT_FALSE(is_isomme_path(dir + "/Channel"));
}

TEST(IsoMme, UnknownChannelListsTheChannels) {
  const ped::test::TempDir tmp;
  const std::string dir = testing::write_isomme(tmp / "unknown", "T002", {{"10HEAD0000PAACXA", "Head X", "g", 1e-4, 0, {1, 2}}});
  const MmeTest t = read_isomme(dir);
  EXPECT_THAT([&] { t.channel("10HEAD0000PAACZA"); },
              ThrowsMessage<InputError>(HasSubstr(
                  "no channel with code or name '10HEAD0000PAACZA' (the channels are: 10HEAD0000PAACXA (Head X))")));
}

TEST(IsoMme, ReportsBrokenFolders) {
  const ped::test::TempDir tmp;
  const std::string r = tmp / "broken";
  fs::create_directories(r + "/empty");
  EXPECT_THAT([&] { read_isomme(r + "/empty"); },
              ThrowsMessage<InputError>(HasSubstr("the folder holds no .mme file, so it is not an ISO-MME test")));

  const std::string dir = testing::write_isomme(r, "T003", {{"10HEAD0000PAACXA", "Head X", "g", 1e-4, 0, {1, 2, 3}}});
  {
    std::ofstream out(dir + "/Channel/T003.001", std::ios::app);
    out << "abc\n";
  }
  EXPECT_THAT([&] { read_isomme(dir); },
              ThrowsMessage<InputError>(HasSubstr("T003.001:14: expected one number per line after the header, found 'abc'")));

  const std::string d2 = testing::write_isomme(r, "T004", {{"10HEAD0000PAACXA", "Head X", "g", 1e-4, 0, {1, 2, 3}}});
  {
    std::ofstream out(d2 + "/Channel/T004.001", std::ios::app);
    out << "4.0\n";
  }
  EXPECT_THAT([&] { read_isomme(d2); },
              ThrowsMessage<InputError>(HasSubstr("'Number of samples' says 3 but the file holds 4 values")));

  testing::MmeChannelSpec explicit_time{"10HEAD0000PAACXA", "Head X", "g", 1e-4, 0, {1, 2}, "explicit"};
  const std::string d3 = testing::write_isomme(r, "T005", {explicit_time});
  EXPECT_THAT([&] { read_isomme(d3); },
              ThrowsMessage<InputError>(HasSubstr("only implicit time (t = t0 + k*dt) is supported")));

  const std::string d4 = testing::write_isomme(r, "T006", {{"10HEAD0000PAACXA", "Head X", "g", 1e-4, 0, {1, 2}},
                                                         {"10HEAD0000PAACYA", "Head Y", "g", 1e-4, 0, {1, 2}}});
  fs::remove(d4 + "/Channel/T006.002");
  EXPECT_THAT([&] { read_isomme(d4); },
              ThrowsMessage<InputError>(HasSubstr("lists 2 channels but the channel file")));
}

}  // namespace
}  // namespace ped::injury
