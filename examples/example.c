/* The library example of README.md (kept identical; tests/install_test.sh builds it). */
#include <stdio.h>
#include "hovalid.h"

int main(void) {
  /* a P2 triangle, Gmsh order: 3 vertices, then the nodes of edges 01, 12, 20 */
  double xyz[12] = {0, 0, 1, 0, 0, 1, 0.5, 0.6, 0.5, 0.5, 0, 0.5}; /* node 3 pushed inside */
  hv_elemtype t = {HV_TRI, 2, HV_LAGRANGE};
  hv_context *ctx; hv_workspace *ws; hv_result r;
  if (hv_context_new(&ctx) || hv_workspace_new(ctx, &ws)) return 1;
  int rc = hv_certify(ws, &t, xyz, NULL, NULL, &r); /* NULL: default options */
  if (rc) { fprintf(stderr, "hovalid: %s\n", hv_strerror(rc)); return 1; }
  printf("%s (%s): min J in [%g, %g]\n", hv_verdict_name(r.verdict),
         hv_status_name(r.status), r.jmin_lower, r.jmin_upper);
  if (r.verdict == HV_INVALID)
    printf("J <= 0 at xi = (%g, %g)\n", r.witness_ref[0], r.witness_ref[1]);
  hv_workspace_free(ws); hv_context_free(ctx);
  return 0;
}
