/* tests/unit/test_output.c: where the library writes (include/plenum/output.h):
 * the kind each target resolves to, a stream that receives nothing before
 * commit, a short write reported and never repeated, several files flushed
 * before any is renamed, and a FIFO read by another thread. */
#define _GNU_SOURCE /* mkdtemp, F_SETPIPE_SZ */
#include <errno.h>
#include <fcntl.h>
#include <pthread.h>
#include <sys/stat.h>
#include <unistd.h>
#include "harness.h"
#include "plenum.h"

static char dir[64];

static const char *in_dir(char *buf, size_t n, const char *name)
{
	snprintf(buf, n, "%s/%s", dir, name);
	return buf;
}

static char *slurp(const char *path, size_t *len)
{
	plenum_buf b = PLENUM_BUF_INIT;
	if (plenum_read_file(&b, path, 1 << 24) < 0) {
		plenum_buf_free(&b);
		return NULL;
	}
	*len = b.len;
	return b.data;
}

static void kinds(void)
{
	char p[256], q[256];
	plenum_output_kind k = PLENUM_OUTPUT_FILE;
	CHECK(plenum_output_kind_of(&k, "-") == 0 && k == PLENUM_OUTPUT_STREAM);
	CHECK(plenum_output_kind_of(&k, "/dev/null") == 0 && k == PLENUM_OUTPUT_STREAM);
	k = PLENUM_OUTPUT_STREAM;
	CHECK(plenum_output_kind_of(&k, in_dir(p, sizeof p, "new.ngc")) == 0 && k == PLENUM_OUTPUT_FILE);
	CHECK_MSG(symlink("/dev/null", in_dir(p, sizeof p, "null-link")) == 0, "%s", strerror(errno));
	CHECK(plenum_output_kind_of(&k, p) == 0 && k == PLENUM_OUTPUT_STREAM);
	CHECK(symlink("nowhere.ngc", in_dir(p, sizeof p, "dangling")) == 0);
	CHECK(plenum_output_kind_of(&k, p) == 0 && k == PLENUM_OUTPUT_FILE);
	CHECK(plenum_output_kind_of(&k, dir) == PLENUM_EIO);
	CHECK_CONTAINS(plenum_error_message(), "is a folder");
	CHECK(plenum_output_kind_of(&k, in_dir(p, sizeof p, "no/such.ngc")) == PLENUM_EIO);
	CHECK_CONTAINS(plenum_error_message(), "does not exist");
	CHECK(plenum_output_kind_of(&k, "") == PLENUM_EIO);
	/* A dangling link into a missing folder cannot be written either. */
	CHECK(symlink(in_dir(q, sizeof q, "no/such.ngc"), in_dir(p, sizeof p, "deep")) == 0);
	CHECK(plenum_output_kind_of(&k, p) == PLENUM_EIO);
	CHECK_CONTAINS(plenum_error_message(), "(a link to ");
}

/* A pipe's write end named as /dev/fd/N, non-blocking, so that a write
 * larger than the pipe takes only part. */
static int small_pipe(int fds[2], char *name, size_t n, size_t *cap)
{
	if (pipe(fds) != 0)
		return -1;
	fcntl(fds[1], F_SETPIPE_SZ, 4096);
	int c = fcntl(fds[1], F_GETPIPE_SZ);
	*cap = c > 0 ? (size_t)c : 65536;
	fcntl(fds[0], F_SETFL, O_NONBLOCK);
	fcntl(fds[1], F_SETFL, O_NONBLOCK);
	snprintf(name, n, "/dev/fd/%d", fds[1]);
	return 0;
}

static size_t drain(int fd, char *buf, size_t n)
{
	size_t got = 0;
	ssize_t r;
	while (got < n && (r = read(fd, buf + got, n - got)) > 0)
		got += (size_t)r;
	return got;
}

static void short_write_is_an_error_and_not_repeated(void)
{
	int fds[2];
	char name[64];
	size_t cap = 0;
	CHECK(small_pipe(fds, name, sizeof name, &cap) == 0);
	size_t len = 3 * cap + 17;
	char *data = malloc(len), *back = malloc(len + 1);
	for (size_t i = 0; i < len; i++)
		data[i] = (char)('a' + i % 26);
	int rc = plenum_write_file_atomic(name, data, len);
	CHECK_EQ_INT(rc, PLENUM_EIO);
	CHECK_CONTAINS(plenum_error_message(), "is not sent again");
	size_t got = drain(fds[0], back, len + 1);
	CHECK_MSG(got == cap, "the pipe holds %zu bytes, expected the %zu it took once", got, cap);
	CHECK(memcmp(back, data, got) == 0);
	close(fds[0]);
	close(fds[1]);
	free(data);
	free(back);
}

static void stream_gets_nothing_before_commit(void)
{
	int fds[2];
	char name[64], back[64];
	size_t cap = 0;
	CHECK(small_pipe(fds, name, sizeof name, &cap) == 0);
	plenum_atomic_file af = PLENUM_ATOMIC_FILE_INIT;
	CHECK(plenum_atomic_open(&af, name) == 0);
	CHECK(af.f != NULL);
	fprintf(af.f, "G0 X1\n");
	fflush(af.f);
	CHECK_EQ_INT(drain(fds[0], back, sizeof back), 0);
	plenum_atomic_abort(&af);
	CHECK_EQ_INT(drain(fds[0], back, sizeof back), 0);
	CHECK(plenum_atomic_open(&af, name) == 0);
	fprintf(af.f, "G0 X2\n");
	CHECK(plenum_atomic_commit(&af) == 0);
	CHECK(af.f == NULL);
	size_t got = drain(fds[0], back, sizeof back);
	CHECK(got == 6 && memcmp(back, "G0 X2\n", 6) == 0);
	close(fds[0]);
	close(fds[1]);
}

static void flush_all_before_renaming_any(void)
{
	char a[256], b[256];
	size_t n = 0;
	CHECK(plenum_write_file_atomic(in_dir(a, sizeof a, "a.tsv"), "old a\n", 6) == 0);
	CHECK(plenum_write_file_atomic(in_dir(b, sizeof b, "b.tsv"), "old b\n", 6) == 0);
	CHECK(chmod(a, 0640) == 0);
	plenum_atomic_file fa = PLENUM_ATOMIC_FILE_INIT, fb = PLENUM_ATOMIC_FILE_INIT;
	CHECK(plenum_atomic_open(&fa, a) == 0 && plenum_atomic_open(&fb, b) == 0);
	fputs("new a\n", fa.f);
	fputs("new b\n", fb.f);
	CHECK(plenum_atomic_flush(&fa) == 0 && plenum_atomic_flush(&fb) == 0);
	char *s = slurp(a, &n);
	CHECK(s && n == 6 && !memcmp(s, "old a\n", 6));
	free(s);
	CHECK(plenum_atomic_commit(&fa) == 0 && plenum_atomic_commit(&fb) == 0);
	s = slurp(a, &n);
	CHECK(s && n == 6 && !memcmp(s, "new a\n", 6));
	free(s);
	s = slurp(b, &n);
	CHECK(s && n == 6 && !memcmp(s, "new b\n", 6));
	free(s);
	struct stat st;
	CHECK(stat(a, &st) == 0 && (st.st_mode & 07777) == 0640);
}

static void abort_keeps_old_file_and_leaves_nothing(void)
{
	char a[256];
	size_t n = 0;
	CHECK(plenum_write_file_atomic(in_dir(a, sizeof a, "keep.xml"), "precious\n", 9) == 0);
	plenum_atomic_file af = PLENUM_ATOMIC_FILE_INIT;
	CHECK(plenum_atomic_open(&af, a) == 0);
	fputs("half", af.f);
	plenum_atomic_abort(&af);
	char *s = slurp(a, &n);
	CHECK(s && n == 9 && !memcmp(s, "precious\n", 9));
	free(s);
	/* Only the files the tests made are left in the folder. */
	char cmd[512];
	snprintf(cmd, sizeof cmd, "ls -A %s | grep -q '^\\.keep'", dir);
	CHECK_MSG(system(cmd) != 0, "a temporary file was left beside keep.xml");
}

typedef struct {
	const char *path;
	char buf[4096];
	size_t n;
} reader;

static void *read_fifo(void *p)
{
	reader *r = p;
	int fd = open(r->path, O_RDONLY);
	ssize_t k;
	if (fd < 0)
		return NULL;
	while (r->n < sizeof r->buf && (k = read(fd, r->buf + r->n, sizeof r->buf - r->n)) > 0)
		r->n += (size_t)k;
	close(fd);
	return NULL;
}

static void fifo_read_by_a_thread(void)
{
	char p[256];
	reader r;
	pthread_t t;
	memset(&r, 0, sizeof r);
	r.path = in_dir(p, sizeof p, "fifo");
	CHECK(mkfifo(p, 0600) == 0);
	CHECK(pthread_create(&t, NULL, read_fifo, &r) == 0);
	plenum_atomic_file af = PLENUM_ATOMIC_FILE_INIT;
	CHECK(plenum_atomic_open(&af, p) == 0);
	CHECK_EQ_INT(af.kind, PLENUM_OUTPUT_STREAM);
	for (int i = 0; i < 100; i++)
		fprintf(af.f, "line %d\n", i);
	CHECK_MSG(plenum_atomic_commit(&af) == 0, "%s", plenum_error_message());
	pthread_join(t, NULL);
	CHECK(r.n > 0 && !memcmp(r.buf, "line 0\nline 1\n", 14));
	CHECK(r.n == 790 && !memcmp(r.buf + r.n - 8, "line 99\n", 8));
	struct stat st;
	CHECK(lstat(p, &st) == 0 && S_ISFIFO(st.st_mode));
}

int main(void)
{
	snprintf(dir, sizeof dir, "%s/plenum-output.XXXXXX", "/tmp");
	if (!mkdtemp(dir)) {
		printf("FAIL mkdtemp\n");
		return 1;
	}
	RUN(kinds);
	RUN(short_write_is_an_error_and_not_repeated);
	RUN(stream_gets_nothing_before_commit);
	RUN(flush_all_before_renaming_any);
	RUN(abort_keeps_old_file_and_leaves_nothing);
	RUN(fifo_read_by_a_thread);
	char cmd[128];
	snprintf(cmd, sizeof cmd, "rm -rf %s", dir);
	if (system(cmd) != 0)
		printf("# could not remove %s\n", dir);
	return HARNESS_END();
}
