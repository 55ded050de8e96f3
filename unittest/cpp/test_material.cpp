/* ----------------------------------------------------------------------
   SPH-FAILURE package for LAMMPS: unit tests of the material file parser
   (MaterialFile) and of the named parameter sets (ParamSet)

   The file format (sph_material.h, doc/sph_material_file.rst): a 'units si|cgs'
   header, 'material NAME' ... 'end' blocks holding 'eos NAME', 'strength NAME'
   and numeric 'KEY VALUE' lines, '#' comments.  Every error a user can make
   must name the file, the line and the offending key so it can be fixed
   without reading the parser; the tests assert on that message text.
------------------------------------------------------------------------- */

#include "sph_material.h"
#include "sph_params.h"

#include "gtest/gtest.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

using namespace SPHFailure;

namespace {

// the good file, one entry per line: line N of the file is kGood[N - 1]
const std::vector<std::string> kGood = {
    "# SPH-FAILURE test material file",    //  1
    "",                                    //  2
    "units si      # values in SI",        //  3
    "",                                    //  4
    "material copper   # Steinberg (1996)",    //  5
    "  eos     mie_gruneisen",             //  6
    "  rho0    8930     # kg/m^3",         //  7
    "  C0      3940",                      //  8
    "  S1      1.489",                     //  9
    "  gamma0  2.02",                      // 10
    "  b       0.47",                      // 11
    "  strength none",                     // 12
    "  weibull_k 6.52e11",                 // 13
    "  weibull_m 2.63",                    // 14
    "end",                                 // 15
    "",                                    // 16
    "# a Tillotson rock, Benz & Asphaug (1999)",    // 17
    "material basalt",                     // 18
    "\teos tillotson",                     // 19
    "\trho0 2700",                         // 20
    "\tA 2.67e10",                         // 21
    "\tB 2.67e10",                         // 22
    "\tE0 4.87e8",                         // 23
    "\ta 0.5",                             // 24
    "\tb 1.5",                             // 25
    "\tEiv 4.72e6",                        // 26
    "\tEcv 1.82e7",                        // 27
    "\talpha 5",                           // 28
    "\tbeta 5",                            // 29
    "end   # basalt",                      // 30
};

const std::string kFile = "test.mat";

std::string join(const std::vector<std::string> &lines, const std::string &eol = "\n")
{
  std::string text;
  for (const auto &l : lines) text += l + eol;
  return text;
}

// edits of the good file by 1-based line number
std::vector<std::string> replaced(int line, const std::string &text)
{
  auto lines = kGood;
  lines.at(line - 1) = text;
  return lines;
}

std::vector<std::string> inserted_after(int line, const std::string &text)
{
  auto lines = kGood;
  lines.insert(lines.begin() + line, text);
  return lines;
}

std::vector<std::string> deleted(int line)
{
  auto lines = kGood;
  lines.erase(lines.begin() + (line - 1));
  return lines;
}

std::vector<std::unique_ptr<Material>> parse(const std::vector<std::string> &lines,
                                             const std::vector<std::string> &wanted = {"copper"},
                                             const std::string &units = "si")
{
  return MaterialFile::parse(join(lines), kFile, units, wanted);
}

std::string error_message(const std::function<void()> &f)
{
  try {
    f();
  } catch (const SPHInputError &e) {
    return e.what();
  } catch (const std::exception &e) {
    ADD_FAILURE() << "wrong exception type: " << e.what();
    return "";
  }
  ADD_FAILURE() << "no SPHInputError thrown";
  return "";
}

std::string parse_error(const std::vector<std::string> &lines,
                        const std::vector<std::string> &wanted = {"copper"},
                        const std::string &units = "si")
{
  return error_message([&] { parse(lines, wanted, units); });
}

::testing::AssertionResult has_substr(const std::string &text, const std::string &sub)
{
  if (text.find(sub) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << sub << "' not in message: " << text;
}

// Mie-Grueneisen expansion branch of Steinberg (1996), written out
double copper_expansion_pressure(double rho, double e)
{
  const double mu = rho / 8930.0 - 1.0;
  return 8930.0 * 3940.0 * 3940.0 * mu + (2.02 + 0.47 * mu) * 8930.0 * e;
}

}    // namespace

/* ---------------------------------------------------------------------- */
/* good files                                                             */
/* ---------------------------------------------------------------------- */

TEST(SPHMaterialFile, GoodFileInWantedOrder)
{
  const auto mats = parse(kGood, {"basalt", "copper"});
  ASSERT_EQ(mats.size(), 2u);
  ASSERT_TRUE(mats[0] && mats[1]);
  EXPECT_EQ(mats[0]->name, "basalt");
  EXPECT_EQ(mats[1]->name, "copper");

  const Material &cu = *mats[1];
  EXPECT_EQ(cu.eos_name, "mie_gruneisen");
  EXPECT_EQ(cu.strength_name, "none");
  ASSERT_TRUE(cu.eos && cu.strength);
  EXPECT_STREQ(cu.eos->name(), "mie_gruneisen");
  EXPECT_TRUE(cu.strength->is_fluid());
  EXPECT_DOUBLE_EQ(cu.rho0, 8930.0);
  EXPECT_DOUBLE_EQ(cu.weibull_k, 6.52e11);
  EXPECT_DOUBLE_EQ(cu.weibull_m, 2.63);
  EXPECT_TRUE(cu.params.has("C0"));
  EXPECT_FALSE(cu.params.has("eos"));
  // the numbers reach the model: pressure against the hand formula
  const double rho = 0.95 * 8930.0, e = 1.0e5;
  EXPECT_NEAR(cu.eos->pressure(rho, e), copper_expansion_pressure(rho, e), 1.0);

  const Material &ba = *mats[0];
  EXPECT_EQ(ba.eos_name, "tillotson");
  EXPECT_EQ(ba.strength_name, "none");    // no strength line: fluid by default
  EXPECT_DOUBLE_EQ(ba.rho0, 2700.0);
  EXPECT_DOUBLE_EQ(ba.weibull_k, 0.0);
  EXPECT_DOUBLE_EQ(ba.weibull_m, 0.0);
  // Tillotson at rho0, e = 0 has no pressure; at eta = 1.2, e = 0: A mu + B mu^2
  EXPECT_NEAR(ba.eos->pressure(2700.0, 0.0), 0.0, 1.0e-3);
  EXPECT_NEAR(ba.eos->pressure(1.2 * 2700.0, 0.0), 2.67e10 * 0.2 + 2.67e10 * 0.04, 1.0);
}

TEST(SPHMaterialFile, ParseAllInFileOrder)
{
  std::string units;
  const auto mats = MaterialFile::parse_all(join(kGood), kFile, "si", &units);
  ASSERT_EQ(mats.size(), 2u);
  EXPECT_EQ(units, "si");
  EXPECT_EQ(mats[0]->name, "copper");
  EXPECT_EQ(mats[1]->name, "basalt");
  EXPECT_DOUBLE_EQ(mats[0]->rho0, 8930.0);
  EXPECT_DOUBLE_EQ(mats[1]->rho0, 2700.0);
  // every numeric key, in file order, with its value (eos/strength are names, not keys)
  const auto items = mats[0]->params.items();
  const std::vector<std::string> keys = {"rho0", "C0", "S1", "gamma0", "b", "weibull_k",
                                         "weibull_m"};
  ASSERT_EQ(items.size(), keys.size());
  for (size_t k = 0; k < keys.size(); k++) EXPECT_EQ(items[k].first, keys[k]);
  EXPECT_DOUBLE_EQ(items[1].second, 3940.0);
  EXPECT_DOUBLE_EQ(items[5].second, 6.52e11);
}

TEST(SPHMaterialFile, ParseAllUnits)
{
  // no run units: the file's own (cgs here), reported back
  std::string units;
  const auto mats = MaterialFile::parse_all(join(replaced(3, "units cgs")), kFile, "", &units);
  EXPECT_EQ(units, "cgs");
  EXPECT_EQ(mats.size(), 2u);
  // run units given: checked as by parse(), naming the units line
  const std::string msg =
      error_message([&] { MaterialFile::parse_all(join(kGood), kFile, "cgs"); });
  EXPECT_TRUE(has_substr(msg, "line 3"));
  EXPECT_TRUE(has_substr(msg, "'cgs'"));
  // the same checks of every block as parse()
  EXPECT_TRUE(has_substr(
      error_message([&] { MaterialFile::parse_all(join(inserted_after(8, "  C00 3940")), kFile, ""); }),
      "line 9: unknown key 'C00'"));
  EXPECT_TRUE(has_substr(error_message([&] { MaterialFile::read_all("/nonexistent/x.mat", ""); }),
                         "cannot open material file"));
}

TEST(SPHMaterialFile, OnlyWantedMaterialsReturned)
{
  auto one = parse(kGood, {"basalt"});
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0]->name, "basalt");
  EXPECT_TRUE(parse(kGood, {}).empty());
}

TEST(SPHMaterialFile, SameMaterialForTwoTypes)
{
  const auto mats = parse(kGood, {"copper", "basalt", "copper"});
  ASSERT_EQ(mats.size(), 3u);
  ASSERT_TRUE(mats[0] && mats[1] && mats[2]);
  EXPECT_EQ(mats[0]->name, "copper");
  EXPECT_EQ(mats[1]->name, "basalt");
  EXPECT_EQ(mats[2]->name, "copper");
  // two independent objects (each atom type owns its models), same physics
  EXPECT_NE(mats[0].get(), mats[2].get());
  EXPECT_NE(mats[0]->eos.get(), mats[2]->eos.get());
  ASSERT_TRUE(mats[2]->eos);
  EXPECT_DOUBLE_EQ(mats[0]->eos->pressure(9000.0, 1.0e5), mats[2]->eos->pressure(9000.0, 1.0e5));
  EXPECT_DOUBLE_EQ(mats[2]->weibull_k, 6.52e11);
}

TEST(SPHMaterialFile, WindowsLineEndingsAndCgs)
{
  // CRLF from an editor on Windows must not break keys or values
  const auto mats = MaterialFile::parse(join(kGood, "\r\n"), kFile, "si", {"copper", "basalt"});
  ASSERT_EQ(mats.size(), 2u);
  EXPECT_DOUBLE_EQ(mats[0]->rho0, 8930.0);
  // cgs file for a cgs run: values are taken as they are
  const auto cgs = parse(replaced(3, "units cgs"), {"basalt"}, "cgs");
  ASSERT_EQ(cgs.size(), 1u);
  EXPECT_DOUBLE_EQ(cgs[0]->rho0, 2700.0);
}

TEST(SPHMaterialFile, ReadFromDisk)
{
  const std::string path = ::testing::TempDir() + "sph_test_material_read.mat";
  {
    std::ofstream out(path);
    out << join(kGood);
  }
  const auto mats = MaterialFile::read(path, "si", {"copper"});
  ASSERT_EQ(mats.size(), 1u);
  EXPECT_EQ(mats[0]->name, "copper");
  // errors carry the path as the file name
  const std::string msg = error_message([&] { MaterialFile::read(path, "si", {"steel"}); });
  EXPECT_TRUE(has_substr(msg, path));
  std::remove(path.c_str());

  const std::string missing = "/nonexistent/dir/none.mat";
  EXPECT_TRUE(has_substr(error_message([&] { MaterialFile::read(missing, "si", {"copper"}); }),
                         missing));
}

/* ---------------------------------------------------------------------- */
/* errors: file, line and key in the message                              */
/* ---------------------------------------------------------------------- */

TEST(SPHMaterialFile, UnknownKey)
{
  const std::string msg = parse_error(inserted_after(8, "  colour 3"));    // line 9
  EXPECT_TRUE(has_substr(msg, "'" + kFile + "'"));
  EXPECT_TRUE(has_substr(msg, "line 9:"));
  EXPECT_TRUE(has_substr(msg, "'colour'"));
  EXPECT_TRUE(has_substr(msg, "unknown key"));
  EXPECT_TRUE(has_substr(msg, "copper"));
  // a key of another model is unknown too (S1 is not a Tillotson parameter)
  const std::string msg2 = parse_error(inserted_after(22, "\tS1 1.5"), {"basalt"});    // line 23
  EXPECT_TRUE(has_substr(msg2, "line 23:"));
  EXPECT_TRUE(has_substr(msg2, "'S1'"));
  EXPECT_TRUE(has_substr(msg2, "basalt"));
}

TEST(SPHMaterialFile, MissingRequiredKey)
{
  // without C0 (line 8) the block opened on line 5 is incomplete
  const std::string msg = parse_error(deleted(8));
  EXPECT_TRUE(has_substr(msg, "'" + kFile + "'"));
  EXPECT_TRUE(has_substr(msg, "line 5:"));
  EXPECT_TRUE(has_substr(msg, "'C0'"));
  EXPECT_TRUE(has_substr(msg, "missing"));
  EXPECT_TRUE(has_substr(msg, "copper"));
}

TEST(SPHMaterialFile, NonNumericValue)
{
  for (const std::string bad : {"fast", "3940m/s", "3,940", "1e"}) {
    const std::string msg = parse_error(replaced(8, "  C0 " + bad));
    EXPECT_TRUE(has_substr(msg, "'" + kFile + "'"));
    EXPECT_TRUE(has_substr(msg, "line 8:"));
    EXPECT_TRUE(has_substr(msg, "'C0'"));
    EXPECT_TRUE(has_substr(msg, "'" + bad + "'"));
    EXPECT_TRUE(has_substr(msg, "not a number"));
  }
  // a number that is not finite is rejected as well
  for (const std::string bad : {"nan", "inf", "1e999"}) {
    const std::string msg = parse_error(replaced(8, "  C0 " + bad));
    EXPECT_TRUE(has_substr(msg, "line 8:"));
    EXPECT_TRUE(has_substr(msg, "'C0'"));
  }
  // a key with no value or two values
  EXPECT_TRUE(has_substr(parse_error(replaced(8, "  C0")), "line 8:"));
  EXPECT_TRUE(has_substr(parse_error(replaced(8, "  C0 3940 4000")), "line 8:"));
}

TEST(SPHMaterialFile, DuplicateKey)
{
  const std::string msg = parse_error(inserted_after(10, "  rho0 8900"));    // line 11
  EXPECT_TRUE(has_substr(msg, "'" + kFile + "'"));
  EXPECT_TRUE(has_substr(msg, "line 11:"));
  EXPECT_TRUE(has_substr(msg, "'rho0'"));
  EXPECT_TRUE(has_substr(msg, "line 7"));    // where it was first set
  // a second eos or strength line is a duplicate too
  const std::string msg2 = parse_error(inserted_after(6, "  eos tillotson"));
  EXPECT_TRUE(has_substr(msg2, "line 7:"));
  EXPECT_TRUE(has_substr(msg2, "eos"));
  EXPECT_TRUE(has_substr(parse_error(inserted_after(12, "  strength none")), "line 13:"));
}

TEST(SPHMaterialFile, UnknownMaterialListsAvailable)
{
  const std::string msg = parse_error(kGood, {"copper", "steel"});
  EXPECT_TRUE(has_substr(msg, "'" + kFile + "'"));
  EXPECT_TRUE(has_substr(msg, "'steel'"));
  EXPECT_TRUE(has_substr(msg, "copper"));
  EXPECT_TRUE(has_substr(msg, "basalt"));
}

TEST(SPHMaterialFile, MissingUnitsHeader)
{
  // material block before any units line: line 4 once line 3 is gone
  const std::string msg = parse_error(deleted(3));
  EXPECT_TRUE(has_substr(msg, "'" + kFile + "'"));
  EXPECT_TRUE(has_substr(msg, "line 4:"));
  EXPECT_TRUE(has_substr(msg, "units"));
  // a file with nothing but comments
  const std::string msg2 =
      error_message([] { MaterialFile::parse("# empty\n\n", kFile, "si", {"copper"}); });
  EXPECT_TRUE(has_substr(msg2, "'" + kFile + "'"));
  EXPECT_TRUE(has_substr(msg2, "units"));
}

TEST(SPHMaterialFile, BadUnitsLines)
{
  const std::string msg = parse_error(replaced(3, "units metal"));
  EXPECT_TRUE(has_substr(msg, "line 3:"));
  EXPECT_TRUE(has_substr(msg, "'metal'"));
  EXPECT_TRUE(has_substr(parse_error(replaced(3, "units")), "line 3:"));
  EXPECT_TRUE(has_substr(parse_error(replaced(4, "units si")), "line 4:"));    // second one
}

TEST(SPHMaterialFile, UnitsMismatch)
{
  const std::string msg = parse_error(kGood, {"copper"}, "cgs");
  EXPECT_TRUE(has_substr(msg, "'" + kFile + "'"));
  EXPECT_TRUE(has_substr(msg, "'si'"));
  EXPECT_TRUE(has_substr(msg, "'cgs'"));
  const std::string msg2 = parse_error(replaced(3, "units cgs"), {"copper"}, "si");
  EXPECT_TRUE(has_substr(msg2, "'cgs'"));
  EXPECT_TRUE(has_substr(msg2, "'si'"));
}

TEST(SPHMaterialFile, UnitsMismatchNamesUnitsLine)
{
  // the 'units' line is what the user has to change: the message should point to it
  EXPECT_TRUE(has_substr(parse_error(kGood, {"copper"}, "cgs"), "line 3"));
}

TEST(SPHMaterialFile, BlockWithoutEnd)
{
  // the last block runs into the end of the file
  const std::string msg = parse_error(deleted(30));
  EXPECT_TRUE(has_substr(msg, "'" + kFile + "'"));
  EXPECT_TRUE(has_substr(msg, "line 18:"));
  EXPECT_TRUE(has_substr(msg, "basalt"));
  EXPECT_TRUE(has_substr(msg, "'end'"));
  // the first block runs into the next 'material' (line 17 once line 15 is gone)
  const std::string msg2 = parse_error(deleted(15));
  EXPECT_TRUE(has_substr(msg2, "line 17:"));
  EXPECT_TRUE(has_substr(msg2, "'end'"));
  EXPECT_TRUE(has_substr(msg2, "line 5"));
  EXPECT_TRUE(has_substr(msg2, "copper"));
  // 'end' takes no argument
  EXPECT_TRUE(has_substr(parse_error(replaced(15, "end copper")), "line 15:"));
}

TEST(SPHMaterialFile, UnknownEosName)
{
  const std::string msg = parse_error(replaced(6, "  eos stiffened_gas"));
  EXPECT_TRUE(has_substr(msg, "'" + kFile + "'"));
  EXPECT_TRUE(has_substr(msg, "'stiffened_gas'"));
  EXPECT_TRUE(has_substr(msg, "copper"));
  EXPECT_TRUE(has_substr(msg, "mie_gruneisen"));    // the list of valid names
  EXPECT_TRUE(has_substr(msg, "tillotson"));
}

TEST(SPHMaterialFile, UnknownEosNameReportsEosLine)
{
  // the parser records the line of the 'eos' keyword: that is the line to fix
  EXPECT_TRUE(has_substr(parse_error(replaced(6, "  eos stiffened_gas")), "line 6:"));
}

TEST(SPHMaterialFile, UnknownStrengthName)
{
  const std::string msg = parse_error(replaced(12, "  strength no_such_model"));
  EXPECT_TRUE(has_substr(msg, "'" + kFile + "'"));
  EXPECT_TRUE(has_substr(msg, "'no_such_model'"));
  EXPECT_TRUE(has_substr(msg, "none"));
}

TEST(SPHMaterialFile, UnknownStrengthNameReportsStrengthLine)
{
  EXPECT_TRUE(has_substr(parse_error(replaced(12, "  strength no_such_model")), "line 12:"));
}

TEST(SPHMaterialFile, MissingEosLine)
{
  const std::string msg = parse_error(deleted(6));
  EXPECT_TRUE(has_substr(msg, "line 5:"));
  EXPECT_TRUE(has_substr(msg, "copper"));
  EXPECT_TRUE(has_substr(msg, "'eos"));
}

TEST(SPHMaterialFile, KeyOutsideBlock)
{
  const std::string msg = parse_error(inserted_after(3, "rho0 8930"));    // line 4
  EXPECT_TRUE(has_substr(msg, "'" + kFile + "'"));
  EXPECT_TRUE(has_substr(msg, "line 4:"));
  EXPECT_TRUE(has_substr(msg, "'rho0'"));
  EXPECT_TRUE(has_substr(msg, "outside"));
  // between two blocks, and a stray 'end'
  EXPECT_TRUE(has_substr(parse_error(inserted_after(15, "  C0 3940")), "line 16:"));
  EXPECT_TRUE(has_substr(parse_error(inserted_after(15, "end")), "line 16:"));
}

TEST(SPHMaterialFile, MaterialDefinedTwice)
{
  const std::string msg = parse_error(replaced(18, "material copper"));
  EXPECT_TRUE(has_substr(msg, "line 18:"));
  EXPECT_TRUE(has_substr(msg, "copper"));
  EXPECT_TRUE(has_substr(msg, "line 5"));
  EXPECT_TRUE(has_substr(parse_error(replaced(5, "material")), "line 5:"));
}

TEST(SPHMaterialFile, ErrorInUnwantedBlockIsReported)
{
  // a typo in basalt is reported even when only copper is used
  const std::string msg = parse_error(replaced(21, "\tA 2.67e10x"), {"copper"});
  EXPECT_TRUE(has_substr(msg, "line 21:"));
  EXPECT_TRUE(has_substr(msg, "'A'"));
  // a misspelt required key is reported as the missing one (the check for
  // unused keys runs after the model took its keys)
  const std::string msg2 = parse_error(replaced(28, "\talhpa 5"), {"copper"});
  EXPECT_TRUE(has_substr(msg2, "'alpha'"));
  EXPECT_TRUE(has_substr(msg2, "basalt"));
}

TEST(SPHMaterialFile, EosParameterErrorsCarryLine)
{
  // a negative sound speed on line 8 is reported on line 8
  const std::string msg = parse_error(replaced(8, "  C0 -3940"));
  EXPECT_TRUE(has_substr(msg, "line 8:"));
  EXPECT_TRUE(has_substr(msg, "'C0'"));
  EXPECT_TRUE(has_substr(msg, "> 0"));
  // negative Weibull parameters
  const std::string msg2 = parse_error(replaced(14, "  weibull_m -2.63"));
  EXPECT_TRUE(has_substr(msg2, "weibull"));
  EXPECT_TRUE(has_substr(msg2, "copper"));
}

TEST(SPHMaterialFile, NulByteIsAnError)
{
  // strtod would stop at the NUL: "8.9\0e3" would be read as 8.9
  std::string line = "  rho0    8.9";
  line += '\0';
  line += "e3";
  const std::string msg = parse_error(replaced(7, line));
  EXPECT_TRUE(has_substr(msg, "line 7: NUL byte in the line of key 'rho0' in material 'copper'"));
  // also outside a block, and on a line of its own
  const std::string msg2 = parse_error(replaced(2, std::string(1, '\0')));
  EXPECT_TRUE(has_substr(msg2, "line 2: NUL byte in the line"));
}

TEST(SPHMaterialFile, UnderflowIsAnError)
{
  // 1e-400 would be 0, 1e-310 a subnormal number with a few digits left
  for (const char *v : {"1e-400", "1e-310", "-1e-320"}) {
    const std::string msg = parse_error(replaced(13, std::string("  weibull_k ") + v));
    EXPECT_TRUE(has_substr(msg, std::string("line 13: value '") + v +
                                    "' of key 'weibull_k' in material 'copper' underflows to 0"));
  }
  // a true zero and the smallest normal double are numbers
  EXPECT_DOUBLE_EQ(parse(replaced(13, "  weibull_k 0"))[0]->weibull_k, 0.0);
  EXPECT_EQ(parse(replaced(13, "  weibull_k 2.2250738585072014e-308"))[0]->weibull_k,
            2.2250738585072014e-308);
}

TEST(SPHMaterialFile, WeibullModulusOutsideTheModelIsAnError)
{
  for (const char *v : {"1e-300", "0.4", "101", "1e300"}) {
    const std::string msg = parse_error(replaced(14, std::string("  weibull_m ") + v));
    EXPECT_TRUE(has_substr(msg, "line 14: key 'weibull_m' of material 'copper' must be in [0.5, 100]"));
  }
  EXPECT_DOUBLE_EQ(parse(replaced(14, "  weibull_m 0.5"))[0]->weibull_m, 0.5);
  EXPECT_DOUBLE_EQ(parse(replaced(14, "  weibull_m 100"))[0]->weibull_m, 100.0);
}

/* ---------------------------------------------------------------------- */
/* ParamSet                                                               */
/* ---------------------------------------------------------------------- */

TEST(SPHParamSet, RequireOptionalAndUse)
{
  ParamSet p("f.mat", "steel", 3);
  p.add("rho0", 7900.0, 4);
  p.add("G0", 7.7e10, 5);
  p.add("zero", 0.0, 6);
  EXPECT_TRUE(p.has("rho0"));
  EXPECT_FALSE(p.has("Y0"));
  EXPECT_DOUBLE_EQ(p.require("rho0"), 7900.0);
  EXPECT_DOUBLE_EQ(p.optional("Y0", 3.4e8), 3.4e8);
  EXPECT_DOUBLE_EQ(p.optional("G0", 1.0), 7.7e10);
  EXPECT_DOUBLE_EQ(p.require_positive("zero", true), 0.0);
  EXPECT_EQ(p.material(), "steel");
  EXPECT_EQ(p.file(), "f.mat");
  EXPECT_EQ(p.where(), "file 'f.mat' line 3: ");
  EXPECT_EQ(p.where("G0"), "file 'f.mat' line 5: ");
  EXPECT_EQ(p.where("absent"), "file 'f.mat' line 3: ");
  // every key was consumed by now
  EXPECT_NO_THROW(p.check_all_used());
}

TEST(SPHParamSet, Errors)
{
  ParamSet p("f.mat", "steel", 3);
  p.add("rho0", 7900.0, 4);
  p.add("G0", -1.0, 5);
  p.add("zero", 0.0, 6);
  p.add("spare", 1.0, 7);

  std::string msg = error_message([&] { p.add("rho0", 1.0, 9); });
  EXPECT_TRUE(has_substr(msg, "line 9:"));
  EXPECT_TRUE(has_substr(msg, "'rho0'"));
  EXPECT_TRUE(has_substr(msg, "line 4"));

  msg = error_message([&] { p.add("Y0", std::nan(""), 10); });
  EXPECT_TRUE(has_substr(msg, "line 10:"));
  EXPECT_TRUE(has_substr(msg, "'Y0'"));

  msg = error_message([&] { p.require("C0"); });
  EXPECT_TRUE(has_substr(msg, "line 3:"));
  EXPECT_TRUE(has_substr(msg, "'C0'"));
  EXPECT_TRUE(has_substr(msg, "steel"));

  msg = error_message([&] { p.require_positive("G0"); });
  EXPECT_TRUE(has_substr(msg, "line 5:"));
  EXPECT_TRUE(has_substr(msg, "'G0'"));
  EXPECT_TRUE(has_substr(msg, "> 0"));

  msg = error_message([&] { p.require_positive("zero"); });
  EXPECT_TRUE(has_substr(msg, "line 6:"));
  EXPECT_TRUE(has_substr(msg, "'zero'"));

  // rho0 and G0 and zero were taken above, 'spare' was not
  p.require("rho0");
  msg = error_message([&] { p.check_all_used(); });
  EXPECT_TRUE(has_substr(msg, "line 7:"));
  EXPECT_TRUE(has_substr(msg, "'spare'"));
}
