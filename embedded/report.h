/*
 * ssi embedded: text records of a sweep, formatted without stdio so the
 * firmware needs no printf.  Values go out as the exact IEEE-754 bits of
 * the double (a float is widened exactly) plus a 7-digit decimal for people.
 */
#ifndef SSI_EMB_REPORT_H
#define SSI_EMB_REPORT_H

#include "sweep.h"

/* Longest line any ssi_emb_* formatter writes, terminator included. */
#define SSI_EMB_LINE_MAX 320

/* Append helpers: write at p, return the new end (always terminated). */
char *ssi_emb_put_str(char *p, const char *s);
char *ssi_emb_put_int(char *p, long v);
char *ssi_emb_put_hex(char *p, double x);   /* "0x" + 16 hex digits      */
char *ssi_emb_put_dec(char *p, double x);   /* "-1.234567e+02", "0", "nan" */

/*
 * "P <label> <index> <omega> <A1> <Phi1> <A2> <Phi2> <A3> <A4> <status>
 * <iters>\n" with every real in ssi_emb_put_hex form: the record the host
 * reference parses.  label must be a short word (<= 32 characters).
 */
void ssi_emb_point_record(char *buf, const char *label,
                          const ssi_emb_point *pt);

/* "# <label> W=... A1=... A2=... A3=... A4=... <status text>\n". */
void ssi_emb_point_text(char *buf, const char *label, const ssi_emb_point *pt);

#endif
