// Unit tests of the scheme's description (rsph_scheme.h): one per LAMMPS instance, the
// parts that the styles register, gone with the last style that holds it. The instances are
// stand-in addresses: the description only keys on them.
#include "rsph_scheme.h"

#include <gtest/gtest.h>

using namespace LAMMPS_NS;

namespace {
LAMMPS *instance(int k)
{
  static char slots[4];
  return reinterpret_cast<LAMMPS *>(&slots[k]);
}

struct Shift : RsphTransport {
  int calls = 0;
  void transport_velocity(const RsphPass1 &) override { calls++; }
};

struct Body : RsphBody {
  void begin_step() override {}
  void place(double) override {}
  void displacement(double *d) const override { d[0] = d[1] = d[2] = 0.0; }
};
}    // namespace

TEST(Scheme, OnePerInstance)
{
  RsphScheme &a = RsphScheme::attach(instance(0));
  RsphScheme &b = RsphScheme::attach(instance(1));
  RsphFluid f;
  RsphScheme::add(a.fluids, &f);
  EXPECT_NE(&a, &b);
  EXPECT_EQ(a.fluids.size(), 1u);
  EXPECT_TRUE(b.fluids.empty());
  EXPECT_EQ(&RsphScheme::of(instance(0)), &a);
  RsphScheme::remove(a.fluids, &f);
  RsphScheme::detach(instance(0));
  RsphScheme::detach(instance(1));
}

TEST(Scheme, GoneWithTheLastStyle)
{
  // two styles hold it: the first to leave does not take the others' parts along
  RsphScheme &s = RsphScheme::attach(instance(2));
  RsphScheme::attach(instance(2));
  Shift shift;
  Body body;
  RsphScheme::add(s.transports, &shift);
  RsphScheme::add(s.movers, &body);
  RsphScheme::remove(s.transports, &shift);
  RsphScheme::detach(instance(2));
  ASSERT_EQ(s.bodies().size(), 1u);
  EXPECT_EQ(s.bodies()[0], &body);
  EXPECT_TRUE(s.transports.empty());
  RsphScheme::remove(s.movers, &body);
  static double row[1] = {0.01}, *dx[1] = {row};
  s.spacing = dx;    // what pair rsph leaves: not seen by the next instance
  s.support = 4.0;
  RsphScheme::detach(instance(2));
  // a new style of an instance at the same address starts from an empty description
  RsphScheme &t = RsphScheme::attach(instance(2));
  EXPECT_TRUE(t.bodies().empty() && t.fluids.empty() && t.refinements.empty() && t.transports.empty());
  EXPECT_EQ(t.spacing, nullptr);
  EXPECT_EQ(t.support, 0.0);
  RsphScheme::detach(instance(2));
}
