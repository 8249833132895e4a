// Unit tests of the checkpoint's state archive (plain C++, in laws_test).
#include <fracas/base/state_archive.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

using fracas::InputError;
using fracas::base::StateArchive;

namespace
{
  /// A part of a run with state of each kind the archive handles.
  struct Part
  {
    std::vector<double>                         u       = {1.5, -2.25, 1e-300};
    std::vector<std::uint8_t>                   flags   = {0, 1, 1};
    double                                      time    = 0.125;
    unsigned long                               step    = 42;
    bool                                        started = true;
    std::string                                 text    = "t,x\n0,1\n";
    std::vector<std::pair<double, std::string>> records = {{0, "a.pvtu"},
                                                           {0.5, "b.pvtu"}};

    void
    serialize(StateArchive &archive)
    {
      StateArchive::Scope scope(archive, "part");
      archive.io_fixed("u", u);
      archive.io("flags", flags);
      archive.io("time", time);
      archive.io("step", step);
      archive.io("started", started);
      archive.io("text", text);
      archive.io("records", records);
    }
  };

  StateArchive
  loading(const StateArchive &saved)
  {
    StateArchive archive(StateArchive::Mode::load);
    for (const auto &e : saved.entries())
      archive.add(e);
    return archive;
  }
} // namespace

TEST(StateArchive, RestoresEveryKindBitForBit)
{
  Part original;
  original.u[1] = std::numeric_limits<double>::quiet_NaN(); // kept as bits
  StateArchive saved(StateArchive::Mode::save);
  original.serialize(saved);
  EXPECT_EQ(saved.entries().front().name, "part/u");

  Part restored;
  restored.u       = {0, 0, 0};
  restored.flags   = {};
  restored.time    = 0;
  restored.step    = 0;
  restored.started = false;
  restored.text.clear();
  restored.records.clear();
  StateArchive archive = loading(saved);
  restored.serialize(archive);
  EXPECT_EQ(restored.u[0], original.u[0]);
  EXPECT_TRUE(std::isnan(restored.u[1]));
  EXPECT_EQ(restored.u[2], original.u[2]);
  EXPECT_EQ(restored.flags, original.flags);
  EXPECT_EQ(restored.time, original.time);
  EXPECT_EQ(restored.step, original.step);
  EXPECT_EQ(restored.started, original.started);
  EXPECT_EQ(restored.text, original.text);
  EXPECT_EQ(restored.records, original.records);
}

TEST(StateArchive, MissingEntryIsRefusedByName)
{
  StateArchive        saved(StateArchive::Mode::save);
  std::vector<double> v = {1, 2};
  saved.io("other", v);
  Part         part;
  StateArchive archive = loading(saved);
  try
    {
      part.serialize(archive);
      FAIL() << "a missing entry was accepted";
    }
  catch (const InputError &e)
    {
      EXPECT_NE(std::string(e.what()).find("<part/u>"), std::string::npos)
        << e.what();
    }
}

TEST(StateArchive, OtherSizeOrTypeIsRefused)
{
  Part         part;
  StateArchive saved(StateArchive::Mode::save);
  part.serialize(saved);

  Part wider;
  wider.u.resize(4); // another mesh: 4 values where the checkpoint has 3
  StateArchive archive = loading(saved);
  EXPECT_THROW(wider.serialize(archive), InputError);

  // The same name with 4-byte values where the checkpoint has 8-byte ones.
  StateArchive        again = loading(saved);
  std::vector<float>  as_float;
  StateArchive::Scope scope(again, "part");
  EXPECT_THROW(again.io("u", as_float), InputError);
}

TEST(StateArchive, AnEntryTwiceIsRefused)
{
  StateArchive saved(StateArchive::Mode::save);
  double       x = 1;
  saved.io("x", x);
  EXPECT_THROW(saved.io("x", x), InputError);
}
