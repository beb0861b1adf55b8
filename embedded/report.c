/*
 * ssi embedded: the record formatters of report.h.  Freestanding C99:
 * integer arithmetic for the hex form, plain double arithmetic for the
 * human-readable decimal (display only; the hex form is the exact one).
 */
#include "report.h"

char *ssi_emb_put_str(char *p, const char *s)
{
    while (*s != '\0')
        *p++ = *s++;
    *p = '\0';
    return p;
}

char *ssi_emb_put_int(char *p, long v)
{
    char tmp[24];
    int n = 0;
    unsigned long u;

    if (v < 0) {
        *p++ = '-';
        u = 0UL - (unsigned long)v;
    } else {
        u = (unsigned long)v;
    }
    do {
        tmp[n++] = (char)('0' + (int)(u % 10UL));
        u /= 10UL;
    } while (u != 0UL);
    while (n > 0)
        *p++ = tmp[--n];
    *p = '\0';
    return p;
}

char *ssi_emb_put_hex(char *p, double x)
{
    static const char digits[] = "0123456789abcdef";
    union {
        double d;
        unsigned char b[sizeof(double)];
    } u;
    unsigned long hi = 0UL, lo = 0UL;
    int i;

    /* Assemble the 64 bits from bytes so the text does not depend on the
     * target's endianness (both ours are little-endian). */
    u.d = x;
    for (i = 7; i >= 4; i--)
        hi = (hi << 8) | u.b[i];
    for (i = 3; i >= 0; i--)
        lo = (lo << 8) | u.b[i];
    *p++ = '0';
    *p++ = 'x';
    for (i = 28; i >= 0; i -= 4)
        *p++ = digits[(hi >> i) & 0xFUL];
    for (i = 28; i >= 0; i -= 4)
        *p++ = digits[(lo >> i) & 0xFUL];
    *p = '\0';
    return p;
}

char *ssi_emb_put_dec(char *p, double x)
{
    long mant;
    int e = 0, i;
    char digs[8];

    if (x != x)
        return ssi_emb_put_str(p, "nan");
    if (x < 0.0) {
        *p++ = '-';
        x = -x;
    }
    if (x > 1.7976931348623157e308)
        return ssi_emb_put_str(p, "inf");
    if (x == 0.0)
        return ssi_emb_put_str(p, "0");
    while (x >= 10.0) {
        x /= 10.0;
        e++;
    }
    while (x < 1.0) {
        x *= 10.0;
        e--;
    }
    mant = (long)(x * 1e6 + 0.5);          /* 7 significant digits */
    if (mant >= 10000000L) {
        mant /= 10;
        e++;
    }
    for (i = 6; i >= 0; i--) {
        digs[i] = (char)('0' + (int)(mant % 10));
        mant /= 10;
    }
    *p++ = digs[0];
    *p++ = '.';
    for (i = 1; i < 7; i++)
        *p++ = digs[i];
    *p++ = 'e';
    *p++ = e < 0 ? '-' : '+';
    if (e < 0)
        e = -e;
    if (e < 10)
        *p++ = '0';
    return ssi_emb_put_int(p, e);
}

void ssi_emb_point_record(char *buf, const char *label,
                          const ssi_emb_point *pt)
{
    char *p = buf;
    int i;

    p = ssi_emb_put_str(p, "P ");
    p = ssi_emb_put_str(p, label);
    *p++ = ' ';
    p = ssi_emb_put_int(p, pt->index);
    *p++ = ' ';
    p = ssi_emb_put_hex(p, (double)pt->omega);
    for (i = 0; i < 6; i++) {
        *p++ = ' ';
        p = ssi_emb_put_hex(p, (double)pt->resp[i]);
    }
    *p++ = ' ';
    p = ssi_emb_put_int(p, pt->status);
    *p++ = ' ';
    p = ssi_emb_put_int(p, pt->iters);
    (void)ssi_emb_put_str(p, "\n");
}

void ssi_emb_point_text(char *buf, const char *label, const ssi_emb_point *pt)
{
    static const char *const names[4] = { " A1=", " A2=", " A3=", " A4=" };
    static const int idx[4] = { 0, 2, 4, 5 };
    char *p = buf;
    int i;

    p = ssi_emb_put_str(p, "# ");
    p = ssi_emb_put_str(p, label);
    p = ssi_emb_put_str(p, " W=");
    p = ssi_emb_put_dec(p, (double)pt->omega);
    for (i = 0; i < 4; i++) {
        p = ssi_emb_put_str(p, names[i]);
        p = ssi_emb_put_dec(p, (double)pt->resp[idx[i]]);
    }
    *p++ = ' ';
    p = ssi_emb_put_str(p, ssi_strerror(pt->status));
    (void)ssi_emb_put_str(p, "\n");
}
