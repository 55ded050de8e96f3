// Global restart records of the fixes (sph_restart_blob.h): a record comes
// back field for field, a buffer of the earlier format (plain doubles) is
// not taken for a record, and the material fingerprint sees a changed value.

#include "sph_restart_blob.h"

#include "gtest/gtest.h"

#include <cstring>
#include <limits>

using namespace SPHFailure;

TEST(RestartRecord, RoundTripKeepsEveryField)
{
  RestartRecord in;
  in.signature = "sph/solid 2 rho:1 stress:6";
  in.values = {1.0, -0.0, 1.0e-300, std::numeric_limits<double>::max(), 0.1 + 0.2};
  in.strings = {"steel_304 0123456789abcdef", "", "NULL"};
  const std::string bytes = pack_record(in);
  RestartRecord out;
  ASSERT_TRUE(unpack_record(bytes.data(), out));
  EXPECT_EQ(out.signature, in.signature);
  ASSERT_EQ(out.values.size(), in.values.size());
  for (size_t k = 0; k < in.values.size(); k++)
    EXPECT_EQ(std::memcmp(&out.values[k], &in.values[k], sizeof(double)), 0) << k;
  EXPECT_EQ(out.strings, in.strings);
}

TEST(RestartRecord, EarlierFormatIsNotARecord)
{
  // the earlier global record of fix sph/solid: have_pred, ntypes, limits
  const double old[4] = {1.0, 1.0, 2.5e-3, 0.0};
  RestartRecord out;
  EXPECT_FALSE(unpack_record(reinterpret_cast<const char *>(old), out));
}

TEST(RestartRecord, FingerprintSeesOneChangedCharacter)
{
  EXPECT_EQ(fnv1a("G0=77e9"), fnv1a("G0=77e9"));
  EXPECT_NE(fnv1a("G0=77e9"), fnv1a("G0=70e9"));
  // the published FNV-1a 64 test value of the empty string
  EXPECT_EQ(fnv1a(""), 0xcbf29ce484222325ull);
}
