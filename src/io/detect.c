/* Format detection: the one room that knows every format.  A file is told by
 * its first bytes (never by its name), and hv_read_mesh hands it to the reader
 * of the table below; adding a format is one reader file (src/io/<fmt>.c),
 * one line of hv_detect_format and one row of the table. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "internal.h"

/* What the first bytes of a file look like.  Magic numbers: netCDF "CDF\1",
 * "CDF\2", "CDF\5" (Exodus II files are netCDF); HDF5 "\x89HDF\r\n\x1a\n"
 * (CGNS and Exodus files written through netCDF-4 are HDF5); gzip 1f 8b;
 * zip "PK\3\4"; Medit starts with "MeshVersionFormatted" (ASCII) or the int 1
 * (binary .meshb: code 1 then the version, little- or big-endian); CGNS's
 * older ADF files "ADF Database" at byte 4. */
static int starts(const char *b, size_t n, const char *s) {
  size_t k = strlen(s);
  return n >= k && !memcmp(b, s, k);
}

int hv_detect_format(const char *head, size_t n, const char **name) {
  const char *nm = "a file of unknown format";
  int f = HV_FMT_UNKNOWN;
  size_t i = 0;
  if (!head) n = 0;
  /* text formats may start with blank lines or a byte-order mark */
  if (n >= 3 && !memcmp(head, "\xEF\xBB\xBF", 3)) i = 3;
  while (i < n && (head[i] == ' ' || head[i] == '\t' || head[i] == '\r' || head[i] == '\n')) i++;
  const char *b = head ? head + i : head;
  size_t m = n - i;
  if (starts(head, n, "CDF\x01") || starts(head, n, "CDF\x02") || starts(head, n, "CDF\x05"))
    { f = HV_FMT_NETCDF; nm = "a netCDF file (Exodus II?)"; }
  else if (starts(head, n, "\x89HDF\r\n\x1a\n")) { f = HV_FMT_HDF5; nm = "an HDF5 file (CGNS or Exodus II?)"; }
  else if (starts(head, n, "\x1f\x8b")) { f = HV_FMT_GZIP; nm = "a gzip-compressed file (decompress it first)"; }
  else if (starts(head, n, "PK\x03\x04")) { f = HV_FMT_ZIP; nm = "a zip archive (extract it first)"; }
  else if (starts(b, m, "$MeshFormat")) { f = HV_FMT_MSH; nm = "a Gmsh .msh file"; }
  else if (starts(b, m, "MFEM NURBS mesh") || starts(b, m, "MFEM NURBS NC-patch mesh"))
    { f = HV_FMT_MFEM_NURBS; nm = "an MFEM NURBS mesh"; }
  else if (starts(b, m, "MFEM ")) { f = HV_FMT_MFEM; nm = "an MFEM mesh"; }
  else if (starts(b, m, "# vtk DataFile")) { f = HV_FMT_VTK_LEGACY; nm = "a legacy VTK file"; }
  else if (starts(b, m, "<?xml") || starts(b, m, "<VTKFile")) {
    /* an XML file: VTK's only if it says so within its first bytes */
    size_t k;
    f = HV_FMT_XML; nm = "an XML file that is not a VTK file";
    for (k = 0; k + 8 <= m; k++)
      if (!memcmp(b + k, "<VTKFile", 8)) { f = HV_FMT_VTK_XML; nm = "a VTK XML file"; break; }
  } else if (starts(b, m, "MeshVersionFormatted")) { f = HV_FMT_MEDIT; nm = "a Medit .mesh file"; }
  else if (n >= 8 && ((!memcmp(head, "\x01\0\0\0", 4)) || !memcmp(head, "\0\0\0\x01", 4)))
    { f = HV_FMT_MEDIT; nm = "a binary Medit .meshb file (or another binary file)"; }
  else if (n > 16 && !memcmp(head + 4, "ADF Database", 12)) { f = HV_FMT_ADF; nm = "a CGNS file (ADF)"; }
  else if (starts(b, m, "$NOD") || starts(b, m, "$ENDNOD")) { f = HV_FMT_UNKNOWN; nm = "a Gmsh MSH 1 file (Gmsh converts it: gmsh FILE -save -format msh41)"; }
  if (name) *name = nm;
  return f;
}

/* the formats hovalid reads, for messages about the others */
#define READS "hovalid reads Gmsh .msh (MSH 2.2, 4.0 and 4.1), VTK unstructured grids (.vtu, legacy .vtk), MFEM meshes, MFEM NURBS meshes, CGNS, Exodus II and Medit files"

static int rd_msh(const char *path, char *buf, size_t len, hv_mesh *m, char *err, size_t errlen) {
  return hv__read_msh_buf(path, buf, len, m, err, errlen, HV__MSH_SEG, NULL);
}

/* format -> reader: exactly one of mesh and nurbs is set.  A reader that finds
 * the file is not its format (an HDF5 file that is not CGNS, a netCDF file that
 * is not Exodus) returns HV_EUNSUPPORTED with err empty: hv_read_mesh then
 * names the file for what it looks like. */
static const struct {
  int format;
  hv__buf_reader mesh;
  int (*nurbs)(const char *path, char *buf, size_t len, hv_nurbs_mesh *m, char *err, size_t errlen);
} readers[] = {
  {HV_FMT_MSH, rd_msh, NULL},
  {HV_FMT_VTK_LEGACY, hv__read_vtk_buf, NULL},
  {HV_FMT_VTK_XML, hv__read_vtk_buf, NULL},
  {HV_FMT_MFEM, hv__read_mfem_mesh_buf, NULL},
  {HV_FMT_MFEM_NURBS, NULL, hv__read_mfem_nurbs_buf},
  {HV_FMT_NETCDF, hv__read_exodus, NULL}, /* Exodus II (Debian's Exodus 6.02 reads no netCDF-4/HDF5) */
  {HV_FMT_HDF5, hv__read_cgns_buf, NULL}, /* CGNS when its root says so */
  {HV_FMT_ADF, hv__read_cgns_buf, NULL},  /* CGNS's older ADF files */
  {HV_FMT_MEDIT, hv__read_medit_buf, NULL},
};

int hv_read_mesh(const char *path, hv_mesh *mesh, hv_nurbs_mesh *nurbs, int *format, char *err, size_t errlen) {
  char *buf;
  size_t len, i;
  const char *what;
  int e, f;
  if (err && errlen) err[0] = 0;
  if (!path || !mesh || !nurbs || !format) return HV_EINVAL;
  memset(mesh, 0, sizeof *mesh);
  memset(nurbs, 0, sizeof *nurbs);
  *format = HV_FMT_UNKNOWN;
  if ((e = hv__load_file(path, &buf, &len, err, errlen))) return e;
  f = hv_detect_format(buf, len < 512 ? len : 512, &what);
  *format = f;
  e = HV_EUNSUPPORTED;
  for (i = 0; i < sizeof readers / sizeof *readers; i++)
    if (readers[i].format == f) {
      e = readers[i].mesh ? readers[i].mesh(path, buf, len, mesh, err, errlen)
                          : readers[i].nurbs(path, buf, len, nurbs, err, errlen);
      break;
    }
  if (e == HV_EUNSUPPORTED && err && errlen && !err[0]) {
    if (len == 0) snprintf(err, errlen, "%s: empty file (%s)", path, READS);
    else snprintf(err, errlen, "%s: this looks like %s, not a mesh hovalid reads (%s)", path, what, READS);
  }
  free(buf);
  return e;
}
