/* Loading an input file into memory: the one place every reader gets its
 * bytes from.  A regular file is read in pieces by every thread; "-" is
 * standard input, read to its end; anything else (a FIFO, a directory, a
 * device) is refused after an fstat made on a descriptor opened with
 * O_NONBLOCK, so that opening a FIFO with no writer does not hang. */
#define _POSIX_C_SOURCE 200809L
#define _DEFAULT_SOURCE /* madvise, MADV_HUGEPAGE */
#include <stdio.h>
#include <sys/stat.h>
#include <fcntl.h>
#include <sys/mman.h>
#include <unistd.h>
#include <stdlib.h>
#include <string.h>
#include <errno.h>
#include <stdarg.h>
#include "internal.h"

void hv__hint_huge(void *p, size_t n) {
#if defined(MADV_HUGEPAGE)
  const uintptr_t H = (uintptr_t)2 << 20;
  uintptr_t a = ((uintptr_t)p + H - 1) / H * H, z = ((uintptr_t)p + n) / H * H;
  if (p && n >= 4 * H && z > a) madvise((void *)a, z - a, MADV_HUGEPAGE);
#else
  (void)p; (void)n;
#endif
}

/* the file into buf[0..len), in pieces read by every thread (the page faults
 * of a fresh buffer and the copies from the page cache are a tenth of the
 * reading time of a large ASCII file); 0 or errno */
static int read_all(int fd, char *buf, size_t len) {
  const size_t piece = (size_t)1 << 23;
  long i, n = (long)((len + piece - 1) / piece);
  int bad = 0;
#pragma omp parallel for schedule(dynamic, 1) reduction(max : bad) if (n > 1)
  for (i = 0; i < n; i++) {
    size_t off = (size_t)i * piece, want = len - off < piece ? len - off : piece;
    int e = 0; /* the private copy of bad starts at INT_MIN: test e, not bad */
    while (want) {
      ssize_t k = pread(fd, buf + off, want, (off_t)off);
      if (k < 0 && errno == EINTR) continue;
      if (k <= 0) { e = k < 0 ? errno : EIO; break; } /* 0: the file shrank while read */
      off += (size_t)k; want -= (size_t)k;
    }
    if (e > bad) bad = e;
  }
  return bad;
}

/* standard input (a pipe, a terminal, a file): read to its end, growing */
static int read_stream(int fd, char **out, size_t *len) {
  size_t cap = 1 << 16, n = 0;
  char *b = malloc(cap + 1);
  if (!b) return ENOMEM;
  while (1) {
    if (n == cap) {
      if (cap > ((size_t)1 << 40)) { free(b); return EFBIG; }
      char *nb = realloc(b, 2 * cap + 1);
      if (!nb) { free(b); return ENOMEM; }
      b = nb; cap *= 2;
    }
    ssize_t k = read(fd, b + n, cap - n);
    if (k < 0 && errno == EINTR) continue;
    if (k < 0) { int e = errno; free(b); return e; }
    if (k == 0) break;
    n += (size_t)k;
  }
  *out = b; *len = n;
  return 0;
}

int hv__load_file(const char *path, char **buf, size_t *len, char *err, size_t errlen) {
  struct stat st;
  int fd, e;
  *buf = NULL; *len = 0;
  if (!path) { if (err && errlen) snprintf(err, errlen, "no file name"); return HV_EINVAL; }
  if (!strcmp(path, "-")) {
    e = read_stream(STDIN_FILENO, buf, len);
    if (e == ENOMEM) return HV_ENOMEM;
    if (e) { if (err && errlen) snprintf(err, errlen, "-: cannot read standard input: %s", strerror(e)); return HV_EIO; }
    (*buf)[*len] = 0;
    return 0;
  }
  fd = open(path, O_RDONLY | O_NONBLOCK);
  if (fd < 0) { if (err && errlen) snprintf(err, errlen, "%s: cannot open: %s", path, strerror(errno)); return HV_EIO; }
  if (fstat(fd, &st)) {
    e = errno; close(fd);
    if (err && errlen) snprintf(err, errlen, "%s: cannot read: %s", path, strerror(e));
    return HV_EIO;
  }
  if (!S_ISREG(st.st_mode)) {
    close(fd);
    if (err && errlen)
      snprintf(err, errlen, "%s: cannot read: %s (hovalid reads regular files, and standard input as '-')", path,
               S_ISDIR(st.st_mode) ? "a directory" : S_ISFIFO(st.st_mode) ? "a FIFO" : "not a regular file");
    return HV_EIO;
  }
  /* regular files never block: back to ordinary reads */
  int fl = fcntl(fd, F_GETFL);
  if (fl >= 0) fcntl(fd, F_SETFL, fl & ~O_NONBLOCK);
  if ((uint64_t)st.st_size >= (uint64_t)SIZE_MAX / 2) {
    close(fd);
    if (err && errlen) snprintf(err, errlen, "%s: cannot read: file too large", path);
    return HV_EIO;
  }
  *len = (size_t)st.st_size;
  *buf = malloc(*len + 1);
  if (!*buf) { close(fd); *len = 0; return HV_ENOMEM; }
  hv__hint_huge(*buf, *len + 1);
  e = read_all(fd, *buf, *len);
  close(fd);
  if (e) {
    free(*buf); *buf = NULL; *len = 0;
    if (err && errlen) snprintf(err, errlen, "%s: read error: %s", path, strerror(e));
    return HV_EIO;
  }
  (*buf)[*len] = 0;
  return 0;
}

int hv__read_file(const char *path, hv_mesh *m, char *err, size_t errlen, hv__buf_reader rd, const char *notthis) {
  char *buf;
  size_t len;
  int e;
  if (err && errlen) err[0] = 0;
  if (!path || !m) return HV_EINVAL;
  memset(m, 0, sizeof *m);
  if ((e = hv__load_file(path, &buf, &len, err, errlen))) return e;
  e = rd(path, buf, len, m, err, errlen);
  if (e == HV_EUNSUPPORTED && notthis && err && errlen && !err[0]) snprintf(err, errlen, "%s: %s", path, notthis);
  free(buf);
  return e;
}

void hv__vmsg(char *err, size_t errlen, const char *path, long line, const char *fmt, va_list ap) {
  int n;
  if (!err || !errlen) return;
  n = line > 0 ? snprintf(err, errlen, "%s:%ld: ", path, line) : snprintf(err, errlen, "%s: ", path);
  if (n >= 0 && (size_t)n < errlen) vsnprintf(err + n, errlen - (size_t)n, fmt, ap);
}

int hv__vfail(int *rc, int code, char *err, size_t errlen, const char *path, long line, const char *fmt, va_list ap) {
  if (*rc) return *rc;
  hv__vmsg(err, errlen, path, line, fmt, ap);
  return *rc = code;
}
