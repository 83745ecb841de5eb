/* SHA-256 (FIPS 180-4) of a byte string or a file, for the provenance of results. */
#ifndef BENDRIG_SHA256_H
#define BENDRIG_SHA256_H

#include <stddef.h>
#include <stdint.h>

struct sha256 {
    uint32_t h[8];
    uint64_t len; /* bytes hashed so far */
    unsigned char buf[64];
    size_t nbuf;
};

void sha256_init(struct sha256 *s);
void sha256_update(struct sha256 *s, const void *data, size_t n);
/* The digest as 64 lowercase hex digits and a NUL into hex. */
void sha256_hex(struct sha256 *s, char hex[65]);
/* The digest of the file at path into hex; 0, or -1 when it cannot be read (hex = ""). */
int sha256_file(const char *path, char hex[65]);

#endif
