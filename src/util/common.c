/* src/util/common.c: the thread-local last error, byte buffers and whole-file
 * reads (writes are in output.c). */
#include <errno.h>
#include <locale.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include "plenum/common.h"
#include "util/common_internal.h"

static _Thread_local char last_error[2048];

const char *plenum_error_message(void)
{
	return last_error;
}

int plenum_error(int code, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	locale_t old = plenum_c_locale_push();
	vsnprintf(last_error, sizeof last_error, fmt, ap);
	plenum_c_locale_pop(old);
	va_end(ap);
	return code;
}

void plenum_error_prefix(const char *fmt, ...)
{
	char prefix[1024], old_msg[sizeof last_error];
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(prefix, sizeof prefix, fmt, ap);
	va_end(ap);
	memcpy(old_msg, last_error, sizeof old_msg);
	snprintf(last_error, sizeof last_error, "%.1000s: %.1000s", prefix, old_msg);
}

void plenum_error_clear(void)
{
	last_error[0] = '\0';
}

/* ---- the C locale, for printing numbers with a point whatever the
 * process's locale is ---- */

static locale_t c_locale;
static pthread_once_t c_locale_once = PTHREAD_ONCE_INIT;

static void c_locale_make(void)
{
	c_locale = newlocale(LC_ALL_MASK, "C", (locale_t)0);
}

locale_t plenum_c_locale(void)
{
	pthread_once(&c_locale_once, c_locale_make);
	return c_locale;
}

locale_t plenum_c_locale_push(void)
{
	locale_t c = plenum_c_locale();
	return c ? uselocale(c) : (locale_t)0;
}

void plenum_c_locale_pop(locale_t old)
{
	if (old)
		uselocale(old);
}

/* ---- buffers ---- */

static int buf_grow(plenum_buf *b, size_t extra)
{
	if (extra > (size_t)-1 / 2 - b->len)
		return plenum_error(PLENUM_ENOMEM, "out of memory");
	size_t need = b->len + extra + 1;
	if (need <= b->cap)
		return 0;
	size_t cap = b->cap ? b->cap : 256;
	while (cap < need)
		cap *= 2;
	char *p = realloc(b->data, cap);
	if (!p)
		return plenum_error(PLENUM_ENOMEM, "out of memory");
	b->data = p;
	b->cap = cap;
	return 0;
}

int plenum_buf_append(plenum_buf *b, const void *data, size_t len)
{
	if (buf_grow(b, len) < 0)
		return PLENUM_ENOMEM;
	if (len)
		memcpy(b->data + b->len, data, len);
	b->len += len;
	b->data[b->len] = '\0';
	return 0;
}

int plenum_buf_puts(plenum_buf *b, const char *s)
{
	return plenum_buf_append(b, s, strlen(s));
}

int plenum_buf_printf(plenum_buf *b, const char *fmt, ...)
{
	va_list ap;
	char small[512];
	locale_t old = plenum_c_locale_push();
	va_start(ap, fmt);
	int n = vsnprintf(small, sizeof small, fmt, ap);
	va_end(ap);
	int rc = 0;
	if (n < 0) {
		rc = plenum_error(PLENUM_EINPUT, "formatting failed");
	} else if ((size_t)n < sizeof small) {
		rc = plenum_buf_append(b, small, (size_t)n);
	} else if ((rc = buf_grow(b, (size_t)n)) == 0) {
		va_start(ap, fmt);
		vsnprintf(b->data + b->len, (size_t)n + 1, fmt, ap);
		va_end(ap);
		b->len += (size_t)n;
	}
	plenum_c_locale_pop(old);
	return rc;
}

void plenum_buf_free(plenum_buf *b)
{
	free(b->data);
	b->data = NULL;
	b->len = b->cap = 0;
}

/* ---- files ---- */

int plenum_read_file(plenum_buf *out, const char *path, size_t max_bytes)
{
	FILE *f = strcmp(path, "-") ? fopen(path, "rb") : stdin;
	if (!f)
		return plenum_error(PLENUM_EIO, "%s: cannot open: %s", path, strerror(errno));
	int rc = 0;
	char chunk[65536];
	size_t n;
	if (f != stdin) {
		struct stat st;
		if (fstat(fileno(f), &st) == 0 && S_ISDIR(st.st_mode)) {
			rc = plenum_error(PLENUM_EIO, "%s: is a folder, not a file", path);
			goto done;
		}
	}
	while ((n = fread(chunk, 1, sizeof chunk, f)) > 0) {
		if (out->len + n > max_bytes) {
			rc = plenum_error(PLENUM_EINPUT, "%s: larger than the limit of %zu bytes",
			                  path, max_bytes);
			goto done;
		}
		if ((rc = plenum_buf_append(out, chunk, n)) < 0)
			goto done;
	}
	if (ferror(f)) {
		rc = plenum_error(PLENUM_EIO, "%s: read error: %s", path, strerror(errno));
		goto done;
	}
	if (!out->data && (rc = plenum_buf_append(out, "", 0)) < 0)
		goto done;
done:
	if (f != stdin)
		fclose(f);
	return rc;
}

const char *plenum_path_extension(const char *path, char *buf, size_t n)
{
	const char *slash = strrchr(path, '/');
	const char *base = slash ? slash + 1 : path;
	const char *dot = strrchr(base, '.');
	size_t i = 0;
	if (dot && dot != base && n) {
		for (dot++; *dot && i + 1 < n; dot++, i++)
			buf[i] = (char)((*dot >= 'A' && *dot <= 'Z') ? *dot - 'A' + 'a' : *dot);
	}
	if (n)
		buf[i] = '\0';
	return buf;
}
