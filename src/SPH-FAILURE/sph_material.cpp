/* ----------------------------------------------------------------------
   SPH-FAILURE package for LAMMPS: material file parser
------------------------------------------------------------------------- */

#include "sph_material.h"

#include "sph_flaws.h"

#include <cerrno>
#include <cfloat>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

using namespace SPHFailure;

namespace {

std::vector<std::string> split_words(const std::string &line)
{
  std::vector<std::string> words;
  std::istringstream in(line.substr(0, line.find('#')));
  std::string w;
  while (in >> w) words.push_back(w);
  return words;
}

enum class Number { kOk, kNotANumber, kUnderflow };

// a value whose magnitude is below the smallest normal double (e.g. 1e-400)
// would silently become 0 (or lose its precision as a subnormal number)
Number parse_number(const std::string &s, double &value)
{
  char *end = nullptr;
  errno = 0;
  value = std::strtod(s.c_str(), &end);
  if (end == s.c_str() || *end != '\0') return Number::kNotANumber;
  if (errno == ERANGE && std::fabs(value) < DBL_MIN) return Number::kUnderflow;
  return Number::kOk;
}

std::string num(double x)
{
  std::ostringstream s;
  s << x;
  return s.str();
}

std::string at(const std::string &file, int line)
{
  return "file '" + file + "' line " + std::to_string(line) + ": ";
}

struct Block {
  std::string name, eos, strength;
  int line = 0, eos_line = 0, strength_line = 0;
  ParamSet params;
};

std::unique_ptr<Material> build(Block &b, const std::string &file, const std::string &units)
{
  if (b.eos.empty())
    throw SPHInputError(at(file, b.line) + "material '" + b.name +
                        "' has no 'eos' line (expected 'eos NAME', NAME one of " +
                        EOS::known_names() + ")");
  // checked here, not only in the factories, so that the message points at
  // the 'eos' / 'strength' line rather than at the start of the block
  if (!EOS::registry().has(b.eos))
    throw SPHInputError(at(file, b.eos_line) + "unknown eos '" + b.eos + "' for material '" +
                        b.name + "' (expected one of " + EOS::known_names() + ")");
  auto m = std::make_unique<Material>();
  m->name = b.name;
  m->eos_name = b.eos;
  m->strength_name = b.strength.empty() ? "none" : b.strength;
  m->eos = EOS::create(b.eos, b.params);
  if (!Strength::is_known(m->strength_name))
    throw SPHInputError(at(file, b.strength_line) + "unknown strength model '" +
                        m->strength_name + "' for material '" + b.name + "' (expected one of " +
                        Strength::known_names() + ")");
  m->strength = Strength::create(m->strength_name, b.params);
  m->units = units;
  if (ThermalModel::requested(b.params)) {
    m->thermal = std::make_unique<ThermalModel>(b.params, units);
  } else {
    for (const char *key : {"T0", "Tm0", "melt_a"})
      if (b.params.has(key))
        throw SPHInputError(b.params.where(key) + "material '" + b.name + "' sets '" + key +
                            "' but has no thermal model (missing key 'cv' or 'atomic_weight')");
    if (m->strength->needs_temperature())
      throw SPHInputError(at(file, b.strength_line ? b.strength_line : b.line) + "material '" +
                          b.name + "': strength '" + m->strength_name +
                          "' needs a temperature: missing key 'cv' or 'atomic_weight'");
  }
  m->rho0 = m->eos->reference_density();
  m->weibull_k = b.params.optional("weibull_k", 0.0);
  m->weibull_m = b.params.optional("weibull_m", 0.0);
  if (m->weibull_k < 0.0 || m->weibull_m < 0.0)
    throw SPHInputError(b.params.where("weibull_k") + "material '" + b.name +
                        "': weibull_k and weibull_m must be >= 0");
  // a modulus outside the range the flaw model represents (sph_flaws.h)
  if (m->weibull_m > 0.0 && (m->weibull_m < kWeibullMinM || m->weibull_m > kWeibullMaxM))
    b.params.reject("weibull_m", "must be in [" + num(kWeibullMinM) + ", " + num(kWeibullMaxM) +
                                     "] (the Weibull modulus), got " + num(m->weibull_m));
  b.params.check_all_used();
  m->params = b.params;
  return m;
}

}    // namespace

namespace {

std::string file_text(const std::string &path)
{
  std::ifstream in(path);
  if (!in) throw SPHInputError("cannot open material file '" + path + "'");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}    // namespace

std::vector<std::unique_ptr<Material>> MaterialFile::read(const std::string &path,
                                                          const std::string &run_units,
                                                          const std::vector<std::string> &wanted)
{
  return parse(file_text(path), path, run_units, wanted);
}

std::vector<std::unique_ptr<Material>> MaterialFile::read_all(const std::string &path,
                                                              const std::string &run_units,
                                                              std::string *file_units)
{
  return parse_all(file_text(path), path, run_units, file_units);
}

namespace {

// the blocks of a file's text and its units, which must be run_units unless any_units
std::vector<Block> read_blocks(const std::string &text, const std::string &file,
                               const std::string &run_units, bool any_units, std::string &units)
{
  std::vector<Block> blocks;
  int units_line = 0;
  Block *open = nullptr;
  std::istringstream in(text);
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    // a NUL byte would end the value where C reads it (strtod): "1.6\0e11" is 1.6
    const auto nul = line.find('\0');
    if (nul != std::string::npos) {
      const auto before = split_words(line.substr(0, nul));
      throw SPHInputError(at(file, lineno) + "NUL byte in the line" +
                          (before.empty() ? "" : " of key '" + before[0] + "'") +
                          (open ? " in material '" + open->name + "'" : "") +
                          " (a binary or damaged file?)");
    }
    const auto w = split_words(line);
    if (w.empty()) continue;
    const std::string &key = w[0];
    if (!open) {
      if (key == "units") {
        if (w.size() != 2)
          throw SPHInputError(at(file, lineno) + "expected 'units STYLE' (si or cgs)");
        if (!units.empty()) throw SPHInputError(at(file, lineno) + "second 'units' line");
        if (!MaterialFile::known_units(w[1]))
          throw SPHInputError(at(file, lineno) + "unknown units '" + w[1] + "' (expected si or cgs)");
        units = w[1];
        units_line = lineno;
      } else if (key == "material") {
        if (w.size() != 2) throw SPHInputError(at(file, lineno) + "expected 'material NAME'");
        if (units.empty())
          throw SPHInputError(at(file, lineno) +
                              "material before the 'units' header (expected 'units si' or 'units cgs' first)");
        for (const auto &b : blocks)
          if (b.name == w[1])
            throw SPHInputError(at(file, lineno) + "material '" + w[1] + "' defined twice (first on line " +
                                std::to_string(b.line) + ")");
        blocks.emplace_back();
        open = &blocks.back();
        open->name = w[1];
        open->line = lineno;
        open->params = ParamSet(file, w[1], lineno);
      } else {
        throw SPHInputError(at(file, lineno) + "unexpected '" + key +
                            "' outside a material block (expected 'units' or 'material NAME')");
      }
      continue;
    }
    if (key == "end") {
      if (w.size() != 1) throw SPHInputError(at(file, lineno) + "expected 'end' alone on its line");
      open = nullptr;
      continue;
    }
    if (key == "material" || key == "units")
      throw SPHInputError(at(file, lineno) + "'" + key + "' inside material '" + open->name +
                          "' (missing 'end' for the block opened on line " +
                          std::to_string(open->line) + ")");
    if (w.size() != 2)
      throw SPHInputError(at(file, lineno) + "expected 'KEY VALUE' in material '" + open->name + "'");
    if (key == "eos" || key == "strength") {
      std::string &slot = (key == "eos") ? open->eos : open->strength;
      if (!slot.empty())
        throw SPHInputError(at(file, lineno) + "second '" + key + "' line in material '" + open->name + "'");
      slot = w[1];
      ((key == "eos") ? open->eos_line : open->strength_line) = lineno;
      continue;
    }
    double value;
    const Number parsed = parse_number(w[1], value);
    if (parsed == Number::kNotANumber)
      throw SPHInputError(at(file, lineno) + "value '" + w[1] + "' of key '" + key +
                          "' in material '" + open->name + "' is not a number");
    if (parsed == Number::kUnderflow)
      throw SPHInputError(at(file, lineno) + "value '" + w[1] + "' of key '" + key +
                          "' in material '" + open->name +
                          "' underflows to 0 (or to a subnormal number): its magnitude is below "
                          "the smallest normal double, " + num(DBL_MIN));
    open->params.add(key, value, lineno);
  }
  if (open)
    throw SPHInputError(at(file, open->line) + "material '" + open->name + "' has no 'end' line");
  if (units.empty()) throw SPHInputError("file '" + file + "': no 'units' header line");
  if (!any_units && units != run_units)
    throw SPHInputError(at(file, units_line) + "material units '" + units +
                        "' do not match the LAMMPS units '" + run_units + "'");
  return blocks;
}

}    // namespace

std::vector<std::unique_ptr<Material>> MaterialFile::parse_all(const std::string &text,
                                                               const std::string &file,
                                                               const std::string &run_units,
                                                               std::string *file_units)
{
  std::string units;
  auto blocks = read_blocks(text, file, run_units, run_units.empty(), units);
  std::vector<std::unique_ptr<Material>> built;
  for (auto &b : blocks) built.push_back(build(b, file, units));
  if (file_units) *file_units = units;
  return built;
}

std::vector<std::unique_ptr<Material>> MaterialFile::parse(const std::string &text,
                                                           const std::string &file,
                                                           const std::string &run_units,
                                                           const std::vector<std::string> &wanted)
{
  std::string units;
  auto blocks = read_blocks(text, file, run_units, false, units);

  // every block is built, so that an error anywhere in the file is reported
  std::vector<std::unique_ptr<Material>> built;
  for (auto &b : blocks) built.push_back(build(b, file, units));

  std::vector<std::unique_ptr<Material>> result;
  for (const auto &name : wanted) {
    std::unique_ptr<Material> *found = nullptr;
    for (auto &m : built)
      if (m && m->name == name) found = &m;
    if (!found) {
      std::string names;
      for (const auto &b : blocks) names += (names.empty() ? "" : ", ") + b.name;
      throw SPHInputError("file '" + file + "': no material named '" + name +
                          "' (the file has: " + names + ")");
    }
    result.push_back(std::move(*found));
    // the same material may be wanted twice (two atom types): rebuild on demand
    for (auto &b : blocks)
      if (b.name == name) *found = build(b, file, units);
  }
  return result;
}
