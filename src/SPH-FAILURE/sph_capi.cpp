/* ----------------------------------------------------------------------
   SPH-FAILURE package for LAMMPS: C API of the physics models
   (declarations and conventions in sph_capi.h)
------------------------------------------------------------------------- */

#include "sph_capi.h"

#include "sph_crack.h"
#include "sph_fragment_defs.h"
#include "sph_kernel.h"
#include "sph_material.h"
#include "sph_params.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

using namespace SPHFailure;

namespace {

constexpr int kVersion = 2;    // 2: sphf_crack_block_radius
enum { OK = 0, INPUT_ERROR = 1, OTHER_ERROR = 2 };

char *copy_string(const std::string &s)
{
  auto *p = static_cast<char *>(std::malloc(s.size() + 1));
  if (p) std::memcpy(p, s.c_str(), s.size() + 1);
  return p;
}

void set(char **slot, const std::string &s)
{
  if (slot) *slot = copy_string(s);
}

void append_string(std::string &out, const std::string &s)
{
  out += '"';
  for (const char c : s) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof(buf), "\\u%04x", static_cast<unsigned>(c));
          out += buf;
        } else {
          out += c;
        }
    }
  }
  out += '"';
}

// shortest text that reads back as the same double (values are finite:
// ParamSet refuses others)
void append_number(std::string &out, double v)
{
  char buf[32];
  for (int digits = 15; digits <= 17; digits++) {
    std::snprintf(buf, sizeof(buf), "%.*g", digits, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  out += buf;
}

// materials: every material of 'file' in file order, units: the file's units
std::string materials_json(const std::vector<std::unique_ptr<Material>> &materials,
                           const std::string &file, const std::string &units)
{
  std::string out = "{\"file\": ";
  append_string(out, file);
  out += ", \"units\": ";
  append_string(out, units);
  out += ", \"materials\": [";
  bool first = true;
  for (const auto &m : materials) {
    out += first ? "{" : ", {";
    first = false;
    out += "\"name\": ";
    append_string(out, m->name);
    out += ", \"eos\": ";
    append_string(out, m->eos_name);
    out += ", \"strength\": ";
    append_string(out, m->strength_name);
    out += ", \"thermal\": ";
    out += m->thermal ? "true" : "false";
    out += ", \"rho0\": ";
    append_number(out, m->rho0);
    out += ", \"weibull_k\": ";
    append_number(out, m->weibull_k);
    out += ", \"weibull_m\": ";
    append_number(out, m->weibull_m);
    out += ", \"params\": {";
    bool first_key = true;
    for (const auto &kv : m->params.items()) {
      if (!first_key) out += ", ";
      first_key = false;
      append_string(out, kv.first);
      out += ": ";
      append_number(out, kv.second);
    }
    out += "}}";
  }
  out += "]}";
  return out;
}

template <class F> int guarded(char **error, F &&body)
{
  try {
    body();
    return OK;
  } catch (SPHInputError &e) {
    set(error, e.what());
    return INPUT_ERROR;
  } catch (std::exception &e) {
    set(error, e.what());
    return OTHER_ERROR;
  } catch (...) {
    set(error, "unknown C++ exception");
    return OTHER_ERROR;
  }
}

}    // namespace

extern "C" {

int sphf_capi_version(void)
{
  return kVersion;
}

const char *sphf_kernel_names(void)
{
  // the list is fixed at compile time (PackageKernels): built once
  static const std::string names = Kernel::known_names();
  return names.c_str();
}

int sphf_kernel_eta_max(const char *name, int dim, double *eta_max, char **error)
{
  return guarded(error, [&] {
    const double e = Kernel::create(name ? name : "", dim).eta_max();
    if (eta_max) *eta_max = e;
  });
}

double sphf_fragment_default_threshold(void)
{
  return kFragmentDefaultThreshold;
}

double sphf_crack_block_radius(void)
{
  return kCrackBlockRadius;
}

void sphf_fragment_cdf_default(int *n, double *fmin, double *fmax)
{
  if (n) *n = kFragmentCdfPoints;
  if (fmin) *fmin = kFragmentCdfMin;
  if (fmax) *fmax = kFragmentCdfMax;
}

int sphf_fragment_ncolumns(void)
{
  return FragmentColumns::NCOLUMNS;
}

const char *sphf_fragment_column_name(int column)
{
  if (column < 0 || column >= FragmentColumns::NCOLUMNS) return nullptr;
  return FragmentColumns::kNames[column];
}

int sphf_material_file_json(const char *path, const char *run_units, char **json, char **error)
{
  return guarded(error, [&] {
    const std::string file = path ? path : "";
    std::string units;
    const auto materials = MaterialFile::read_all(file, run_units ? run_units : "", &units);
    set(json, materials_json(materials, file, units));
  });
}

int sphf_material_text_json(const char *text, const char *filename, const char *run_units,
                            char **json, char **error)
{
  return guarded(error, [&] {
    const std::string file = filename ? filename : "(text)";
    std::string units;
    const auto materials =
        MaterialFile::parse_all(text ? text : "", file, run_units ? run_units : "", &units);
    set(json, materials_json(materials, file, units));
  });
}

void sphf_free(char *p)
{
  std::free(p);
}

}    // extern "C"
