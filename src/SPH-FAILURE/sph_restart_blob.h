/* -*- c++ -*- ----------------------------------------------------------
   SPH-FAILURE package for LAMMPS
   Global restart records of the SPH-FAILURE fixes.

   LAMMPS hands a fix its global restart record without its length, so a
   record carries a magic word and its own length, then a layout signature
   (the fix style, a format version and the per-atom fields with their
   sizes, compared on reading so that a file whose per-atom values are in
   another order or of other sizes is refused instead of being read by
   position), the global values and a list of strings.  LAMMPS-free.
------------------------------------------------------------------------- */

#ifndef SPH_FAILURE_RESTART_BLOB_H
#define SPH_FAILURE_RESTART_BLOB_H

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace SPHFailure {

struct RestartRecord {
  std::string signature;
  std::vector<double> values;
  std::vector<std::string> strings;
};

namespace restart_detail {
static constexpr char kMagic[8] = {'S', 'P', 'H', 'F', 'R', 'E', 'C', '1'};

inline void put_u64(std::string &out, uint64_t v)
{
  out.append(reinterpret_cast<const char *>(&v), sizeof(v));
}
inline void put_str(std::string &out, const std::string &s)
{
  put_u64(out, s.size());
  out += s;
}
inline uint64_t get_u64(const char *&p)
{
  uint64_t v;
  std::memcpy(&v, p, sizeof(v));
  p += sizeof(v);
  return v;
}
inline std::string get_str(const char *&p)
{
  const uint64_t n = get_u64(p);
  std::string s(p, n);
  p += n;
  return s;
}
}    // namespace restart_detail

// the bytes of a record (magic, total length, signature, values, strings)
inline std::string pack_record(const RestartRecord &r)
{
  using namespace restart_detail;
  std::string body;
  put_str(body, r.signature);
  put_u64(body, r.values.size());
  body.append(reinterpret_cast<const char *>(r.values.data()), r.values.size() * sizeof(double));
  put_u64(body, r.strings.size());
  for (const auto &s : r.strings) put_str(body, s);
  std::string out(kMagic, sizeof(kMagic));
  put_u64(out, body.size());
  return out + body;
}

// false if buf does not start with a record (a file of an earlier version)
inline bool unpack_record(const char *buf, RestartRecord &r)
{
  using namespace restart_detail;
  if (std::memcmp(buf, kMagic, sizeof(kMagic)) != 0) return false;
  const char *p = buf + sizeof(kMagic);
  get_u64(p);    // length of the body
  r.signature = get_str(p);
  r.values.resize(get_u64(p));
  std::memcpy(r.values.data(), p, r.values.size() * sizeof(double));
  p += r.values.size() * sizeof(double);
  r.strings.resize(get_u64(p));
  for (auto &s : r.strings) s = get_str(p);
  return true;
}

// FNV-1a, 64 bit: a fingerprint of a material block, not a security hash
inline uint64_t fnv1a(const std::string &s)
{
  uint64_t h = 0xcbf29ce484222325ull;    // FNV offset basis
  for (unsigned char c : s) {
    h ^= c;
    h *= 0x100000001b3ull;    // FNV prime
  }
  return h;
}

}    // namespace SPHFailure

#endif
