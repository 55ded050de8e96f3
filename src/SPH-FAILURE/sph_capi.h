/* -*- c -*- ------------------------------------------------------------
   SPH-FAILURE package for LAMMPS
   C API of the physics models (no LAMMPS), built as the shared library
   libsphfailure_models.so and installed beside the plugin.  It gives the
   Python package the numbers and the material-file parser of the C++ code,
   so that they exist in one place only:

   - the kernel names and their support eta_max (from SPHFailure::Kernel);
   - the default failure threshold of compute sph/fragment/atom, the default
     sample grid of the mass distribution and the column names of the
     compute sph/fragments table (sph_fragment_defs.h);
   - the material data of a material file as the C++ parser reads it
     (SPHFailure::MaterialFile), as JSON.

   Conventions: functions that can fail return 0 on success and 1 on an
   input error, whose text (that of SPHInputError, as LAMMPS would report
   it) is returned in *error; 2 for any other failure.  Strings returned in
   *json / *error are allocated by the library and released with sphf_free.
------------------------------------------------------------------------- */

#ifndef SPH_FAILURE_CAPI_H
#define SPH_FAILURE_CAPI_H

#ifdef __cplusplus
extern "C" {
#endif

/* version of this interface (incremented when a function changes) */
int sphf_capi_version(void);

/* kernel names accepted by pair sph/solid, as "cubic, wendland2, wendland4" */
const char *sphf_kernel_names(void);
/* support radius in units of h of kernel 'name' in 'dim' dimensions */
int sphf_kernel_eta_max(const char *name, int dim, double *eta_max, char **error);

/* default threshold of compute sph/fragment/atom (failed: D >= threshold) */
double sphf_fragment_default_threshold(void);
/* blocking radius of a failed node, in units of its spacing, of the
   visibility criterion of cracks (pair sph/solid, compute
   sph/fragment/atom) */
double sphf_crack_block_radius(void);
/* default sample grid of the cumulative mass distribution of compute
   sph/fragments (keyword cdf N fmin fmax) */
void sphf_fragment_cdf_default(int *n, double *fmin, double *fmax);
/* number of columns of the compute sph/fragments table and their names
   (column 0 ... ncolumns-1; NULL outside) */
int sphf_fragment_ncolumns(void);
const char *sphf_fragment_column_name(int column);

/* every material of a material file, parsed and checked as pair_coeff
   does for the LAMMPS units 'run_units' ("si", "cgs"; NULL or "": the
   file's own units), as a JSON object:
     {"file": F, "units": U,
      "materials": [{"name": N, "eos": E, "strength": S, "thermal": true|false,
                     "rho0": R, "weibull_k": K, "weibull_m": M,
                     "params": {KEY: VALUE, ...}}, ...]}
   in file order; "params" holds every numeric key of the block, "strength"
   is "none" when the block names none.  The _text variant parses the text
   'text', naming it 'filename' in messages. */
int sphf_material_file_json(const char *path, const char *run_units, char **json, char **error);
int sphf_material_text_json(const char *text, const char *filename, const char *run_units,
                            char **json, char **error);

/* release a string returned by this library */
void sphf_free(char *p);

#ifdef __cplusplus
}
#endif

#endif
