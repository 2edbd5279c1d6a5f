/* src/util/output.c: where plenum writes, by the rules of plenum/output.h: a
 * regular file is replaced through a temporary file in its folder and a
 * rename, a link is followed to its target, and a device, FIFO or socket
 * is opened and written directly, once, when the output is complete. */
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <pthread.h>
#include <signal.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <time.h>
#include <unistd.h>
#include "plenum/common.h"

/* The kernel's own limit on links followed in one path (ELOOP). */
#define LINKS_MAX 40

/* Where a path leads. */
typedef struct {
	int kind;       /* plenum_output_kind */
	char *target;   /* the path with its links followed; NULL for "-" */
	int fd;         /* a descriptor the path names, else -1 */
	int exists;     /* target exists */
	struct stat st; /* target's, when it exists */
} where;

static char *dup_n(const char *s, size_t n)
{
	char *r = malloc(n + 1);
	if (r) {
		memcpy(r, s, n);
		r[n] = '\0';
	}
	return r;
}

/* How messages name the output: the path, and the target it links to. */
static const char *describe(char *buf, size_t n, const char *path, const char *target)
{
	if (!strcmp(path, "-"))
		snprintf(buf, n, "standard output");
	else if (!target || !strcmp(path, target))
		snprintf(buf, n, "%s", path);
	else
		snprintf(buf, n, "%s (a link to %s)", path, target);
	return buf;
}

/* The descriptor that /dev/stdout, /dev/fd/N or /proc/self/fd/N names, else
 * -1.  Such a path is an open file of this process: it is written at that
 * descriptor's offset, as the shell's redirection set it, not replaced. */
static int named_fd(const char *p)
{
	if (!strcmp(p, "/dev/stdin"))
		return 0;
	if (!strcmp(p, "/dev/stdout"))
		return 1;
	if (!strcmp(p, "/dev/stderr"))
		return 2;
	const char *n = !strncmp(p, "/dev/fd/", 8)         ? p + 8
	                : !strncmp(p, "/proc/self/fd/", 14) ? p + 14
	                                                    : NULL;
	if (!n || !*n)
		return -1;
	long v = 0;
	for (; *n; n++) {
		if (*n < '0' || *n > '9' || v > INT_MAX / 10 - 1)
			return -1;
		v = v * 10 + (*n - '0');
	}
	return (int)v;
}

/* The text of link p (its size from lstat may be 0 for /proc's links). */
static char *read_link(const char *p, size_t hint)
{
	size_t cap = hint + 1 > 256 ? hint + 1 : 256;
	for (;;) {
		char *b = malloc(cap);
		if (!b)
			return NULL;
		ssize_t n = readlink(p, b, cap);
		if (n < 0) {
			int e = errno;
			free(b);
			errno = e;
			return NULL;
		}
		if ((size_t)n < cap) {
			b[n] = '\0';
			return b;
		}
		free(b);
		if (cap > 65536) {
			errno = ENAMETOOLONG;
			return NULL;
		}
		cap *= 2;
	}
}

/* The length of p's folder part, with its slash ("" for a bare name). */
static size_t folder_len(const char *p)
{
	const char *slash = strrchr(p, '/');
	return slash ? (size_t)(slash - p) + 1 : 0;
}

/* Link text t read from the link at p: a relative one is relative to p's
 * folder, not to the working folder. */
static char *join_link(const char *p, const char *t)
{
	size_t d = t[0] == '/' ? 0 : folder_len(p), n = strlen(t);
	char *r = malloc(d + n + 1);
	if (r) {
		memcpy(r, p, d);
		memcpy(r + d, t, n + 1);
	}
	return r;
}

/* A new or replaced file needs its folder to exist and take files. */
static int check_folder(const char *name, const char *target)
{
	size_t d = folder_len(target);
	if (!target[d])
		return plenum_error(PLENUM_EIO, "%s: names a folder; give a file name inside it", name);
	char *dir = d ? dup_n(target, d) : dup_n(".", 1);
	struct stat st;
	int rc = 0;
	if (!dir)
		return plenum_error(PLENUM_ENOMEM, "out of memory");
	if (stat(dir, &st) < 0) {
		if (errno == ENOENT)
			rc = plenum_error(PLENUM_EIO, "%s: cannot write: the folder %s does not exist", name, dir);
		else
			rc = plenum_error(PLENUM_EIO, "%s: cannot write in the folder %s: %s", name, dir,
			                  strerror(errno));
	} else if (!S_ISDIR(st.st_mode)) {
		rc = plenum_error(PLENUM_EIO, "%s: cannot write: %s is not a folder", name, dir);
	} else if (access(dir, W_OK | X_OK) != 0) {
		rc = plenum_error(PLENUM_EIO, "%s: cannot write in the folder %s: %s", name, dir,
		                  strerror(errno));
	}
	free(dir);
	return rc;
}

static int resolve(where *w, const char *path)
{
	char name[1200];
	char *cur = NULL;
	int rc = 0;
	w->kind = PLENUM_OUTPUT_FILE;
	w->target = NULL;
	w->fd = -1;
	w->exists = 0;
	if (!*path)
		return plenum_error(PLENUM_EIO, "an empty output path");
	if (!strcmp(path, "-")) {
		w->kind = PLENUM_OUTPUT_STREAM;
		w->fd = STDOUT_FILENO;
		return 0;
	}
	if (!(cur = dup_n(path, strlen(path))))
		return plenum_error(PLENUM_ENOMEM, "out of memory");
	for (int hops = 0;; hops++) {
		int nfd = named_fd(cur);
		if (nfd >= 0) {
			if (fstat(nfd, &w->st) < 0) {
				rc = plenum_error(PLENUM_EIO, "%s: descriptor %d is not open",
				                  describe(name, sizeof name, path, cur), nfd);
				goto done;
			}
			w->kind = PLENUM_OUTPUT_STREAM;
			w->fd = nfd;
			w->exists = 1;
			break;
		}
		if (lstat(cur, &w->st) < 0) {
			if (errno == ENOENT)
				break;
			rc = plenum_error(PLENUM_EIO, "%s: cannot write: %s",
			                  describe(name, sizeof name, path, cur), strerror(errno));
			goto done;
		}
		if (!S_ISLNK(w->st.st_mode)) {
			w->exists = 1;
			break;
		}
		if (hops == LINKS_MAX) {
			rc = plenum_error(PLENUM_EIO, "%s: more than %d symbolic links in a row (a loop?)",
			                  path, LINKS_MAX);
			goto done;
		}
		char *text = read_link(cur, (size_t)w->st.st_size);
		if (!text) {
			rc = plenum_error(PLENUM_EIO, "%s: cannot read the link %s: %s", path, cur,
			                  strerror(errno));
			goto done;
		}
		char *next = join_link(cur, text);
		free(text);
		free(cur);
		if (!(cur = next)) {
			rc = plenum_error(PLENUM_ENOMEM, "out of memory");
			goto done;
		}
	}
	describe(name, sizeof name, path, cur);
	if (w->fd >= 0) {
		if (S_ISDIR(w->st.st_mode))
			rc = plenum_error(PLENUM_EIO, "%s: is a folder, not a file", name);
	} else if (w->exists) {
		mode_t m = w->st.st_mode;
		if (S_ISDIR(m))
			rc = plenum_error(PLENUM_EIO, "%s: is a folder; give a file name inside it", name);
		else if (S_ISBLK(m))
			rc = plenum_error(PLENUM_EIO, "%s: is a block device (a disk); plenum writes only to "
			                  "files, character devices, FIFOs and sockets", name);
		else if (S_ISCHR(m) || S_ISFIFO(m) || S_ISSOCK(m))
			w->kind = PLENUM_OUTPUT_STREAM;
		else if (!S_ISREG(m))
			rc = plenum_error(PLENUM_EIO, "%s: is neither a file nor a device, FIFO or socket", name);
		if (rc == 0 && access(cur, W_OK) != 0)
			rc = plenum_error(PLENUM_EIO, "%s: cannot write: %s", name, strerror(errno));
	}
	if (rc == 0 && w->kind == PLENUM_OUTPUT_FILE)
		rc = check_folder(name, cur);
done:
	if (rc < 0)
		free(cur);
	else
		w->target = cur;
	return rc;
}

int plenum_output_kind_of(plenum_output_kind *out, const char *path)
{
	where w;
	int rc = resolve(&w, path);
	if (rc == 0)
		*out = (plenum_output_kind)w.kind;
	free(w.target);
	return rc;
}

/* Temporary files of atomic writes in progress, so that a signal handler can
 * remove them.  A fixed table keeps the handler async-signal-safe; it holds
 * more than the 32 files that `plenum report --data` has open at once. */
#define ATOMIC_SLOTS 64
static char *volatile atomic_tmp[ATOMIC_SLOTS];
static pthread_mutex_t atomic_lock = PTHREAD_MUTEX_INITIALIZER;

static void atomic_register(char *tmp)
{
	pthread_mutex_lock(&atomic_lock);
	for (int i = 0; i < ATOMIC_SLOTS; i++)
		if (!atomic_tmp[i]) {
			atomic_tmp[i] = tmp;
			break;
		}
	pthread_mutex_unlock(&atomic_lock);
}

static void atomic_unregister(const char *tmp)
{
	pthread_mutex_lock(&atomic_lock);
	for (int i = 0; i < ATOMIC_SLOTS; i++)
		if (atomic_tmp[i] == tmp)
			atomic_tmp[i] = NULL;
	pthread_mutex_unlock(&atomic_lock);
}

void plenum_atomic_cleanup_signal(void)
{
	for (int i = 0; i < ATOMIC_SLOTS; i++) {
		char *t = atomic_tmp[i];
		if (t)
			unlink(t);
	}
}

/* Frees everything of af; the temporary file, if any, must be gone. */
static void release(plenum_atomic_file *af)
{
	if (af->tmp)
		atomic_unregister(af->tmp);
	free(af->tmp);
	free(af->target);
	free(af->path);
	free(af->mem);
	af->f = NULL;
	af->path = af->target = af->tmp = af->mem = NULL;
	af->mem_len = 0;
	af->fd = -1;
}

/* The temporary file beside target.  open(O_EXCL) with mode 0666, unlike
 * mkstemp's 0600, lets the umask and a folder's default ACL decide a new
 * file's permissions, as for any file a program creates. */
static int open_file(plenum_atomic_file *af, const where *w, const char *name)
{
	static atomic_uint counter;
	size_t d = folder_len(af->target);
	const char *base = af->target + d;
	size_t cap = d + 256;
	int fd = -1;
	if (!(af->tmp = malloc(cap)))
		return plenum_error(PLENUM_ENOMEM, "out of memory");
	for (int tries = 0; tries < 100; tries++) {
		/* The base is cut so that the name stays within NAME_MAX. */
		snprintf(af->tmp, cap, "%.*s.%.200s.%ld.%u", (int)d, af->target, base, (long)getpid(),
		         atomic_fetch_add(&counter, 1u));
		fd = open(af->tmp, O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
		if (fd >= 0 || errno != EEXIST)
			break;
	}
	if (fd < 0) {
		int e = errno;
		free(af->tmp);
		af->tmp = NULL;
		return plenum_error(PLENUM_EIO, "%s: cannot write: %s", name, strerror(e));
	}
	atomic_register(af->tmp);
	if (w->exists) {
		/* The replacement keeps the old file's permissions and, where this
		 * process may give it away (root), its owner; set-id bits stay only
		 * on a file whose owner stayed. */
		mode_t mode = w->st.st_mode & 07777;
		if ((w->st.st_uid != geteuid() || w->st.st_gid != getegid()) &&
		    fchown(fd, w->st.st_uid, w->st.st_gid) != 0)
			mode &= ~(mode_t)(S_ISUID | S_ISGID);
		if (fchmod(fd, mode) != 0) {
			int e = errno;
			close(fd);
			unlink(af->tmp);
			return plenum_error(PLENUM_EIO, "%s: cannot keep the permissions: %s", name, strerror(e));
		}
	}
	if (!(af->f = fdopen(fd, "wb"))) {
		int e = errno;
		close(fd);
		unlink(af->tmp);
		return plenum_error(PLENUM_EIO, "%s: cannot write: %s", name, strerror(e));
	}
	return 0;
}

/* Opens where path leads: a temporary file, or for a stream (with buffer)
 * a memory stream that holds the bytes until commit. */
static int begin(plenum_atomic_file *af, const char *path, int buffer)
{
	where w;
	char name[1200];
	int rc;
	*af = (plenum_atomic_file)PLENUM_ATOMIC_FILE_INIT;
	if ((rc = resolve(&w, path)) < 0)
		return rc;
	af->target = w.target;
	af->kind = w.kind;
	af->fd = w.fd;
	if (!(af->path = dup_n(path, strlen(path)))) {
		rc = plenum_error(PLENUM_ENOMEM, "out of memory");
		goto done;
	}
	describe(name, sizeof name, path, af->target);
	if (af->kind == PLENUM_OUTPUT_FILE)
		rc = open_file(af, &w, name);
	else if (buffer && !(af->f = open_memstream(&af->mem, &af->mem_len)))
		rc = plenum_error(PLENUM_ENOMEM, "out of memory");
done:
	if (rc < 0)
		release(af);
	return rc;
}

int plenum_atomic_open(plenum_atomic_file *af, const char *path)
{
	return begin(af, path, 1);
}

/* Writes len bytes to fd once.  A write that takes only part is an error:
 * what a device took cannot be taken back, and sending the rest again after
 * a failure could send a line twice.  Only a write interrupted before it
 * took anything (EINTR) is repeated.  With own_pipe, the reader of a FIFO
 * or socket that plenum opened going away is an error with a message, not
 * a silent SIGPIPE; standard output keeps the usual SIGPIPE of a pipeline
 * such as `plenum ... -o - | head`. */
static int send_fd(int fd, const char *data, size_t len, const char *name, int own_pipe)
{
	sigset_t pipe_set, old, pending;
	int rc = 0, was_pending = 0, broken = 0;
	size_t done = 0;
	if (own_pipe) {
		sigemptyset(&pipe_set);
		sigaddset(&pipe_set, SIGPIPE);
		pthread_sigmask(SIG_BLOCK, &pipe_set, &old);
		if (sigpending(&pending) == 0)
			was_pending = sigismember(&pending, SIGPIPE) == 1;
	}
	while (done < len) {
		ssize_t n = write(fd, data + done, len - done);
		if (n < 0 && errno == EINTR)
			continue;
		if (n < 0) {
			broken = errno == EPIPE;
			if (done)
				rc = plenum_error(PLENUM_EIO, "%s: write error after %zu of %zu bytes: %s", name,
				                  done, len, strerror(errno));
			else
				rc = plenum_error(PLENUM_EIO, "%s: write error: %s", name, strerror(errno));
			break;
		}
		done += (size_t)n;
		if (done < len) {
			rc = plenum_error(PLENUM_EIO, "%s: write error: it took only %zu of %zu bytes; the rest "
			                  "is not sent again, so that no line arrives twice", name, done, len);
			break;
		}
	}
	if (own_pipe) {
		/* A reader that leaves during a write makes it return short and
		 * still raises SIGPIPE: taken here, it is the reason. */
		if (!was_pending && sigpending(&pending) == 0 && sigismember(&pending, SIGPIPE) == 1) {
			struct timespec zero = {0, 0};
			while (sigtimedwait(&pipe_set, NULL, &zero) < 0 && errno == EINTR)
				;
			broken = 1;
		}
		pthread_sigmask(SIG_SETMASK, &old, NULL);
	}
	if (broken && done < len)
		rc = plenum_error(PLENUM_EIO, "%s: write error: the reader closed it after %zu of %zu "
		                  "bytes", name, done, len);
	return rc;
}

/* Opens a device, FIFO or socket for writing.  A serial port can wait in
 * open() for its modem's carrier, so devices open without waiting; a FIFO
 * must wait for its reader, as a shell's `>` does. */
static int open_stream(int *out, const char *target, const char *name)
{
	struct stat st;
	int fd = -1;
	*out = -1;
	if (stat(target, &st) < 0)
		return plenum_error(PLENUM_EIO, "%s: cannot open: %s", name, strerror(errno));
	if (S_ISSOCK(st.st_mode)) {
		struct sockaddr_un a;
		memset(&a, 0, sizeof a);
		a.sun_family = AF_UNIX;
		if (strlen(target) >= sizeof a.sun_path)
			return plenum_error(PLENUM_EIO, "%s: the socket's path is too long", name);
		memcpy(a.sun_path, target, strlen(target) + 1);
		int types[2] = {SOCK_STREAM, SOCK_DGRAM};
		for (int i = 0; i < 2; i++) {
			if ((fd = socket(AF_UNIX, types[i], 0)) < 0)
				break;
			if (connect(fd, (const struct sockaddr *)&a, sizeof a) == 0)
				break;
			int e = errno;
			close(fd);
			fd = -1;
			errno = e;
			if (e != EPROTOTYPE)
				break;
		}
		if (fd < 0)
			return plenum_error(PLENUM_EIO, "%s: cannot connect: %s", name, strerror(errno));
		*out = fd;
		return 0;
	}
	int flags = O_WRONLY | O_NOCTTY | O_CLOEXEC | (S_ISCHR(st.st_mode) ? O_NONBLOCK : 0);
	do
		fd = open(target, flags);
	while (fd < 0 && errno == EINTR);
	if (fd < 0)
		return plenum_error(PLENUM_EIO, "%s: cannot open: %s", name, strerror(errno));
	/* Between the check at open and now the path may have become a file,
	 * which a write without O_TRUNC would overwrite in part. */
	if (fstat(fd, &st) < 0 || !(S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode))) {
		close(fd);
		return plenum_error(PLENUM_EIO, "%s: is no longer a device or FIFO; nothing written", name);
	}
	if (flags & O_NONBLOCK) {
		int fl = fcntl(fd, F_GETFL);
		if (fl < 0 || fcntl(fd, F_SETFL, fl & ~O_NONBLOCK) < 0) {
			int e = errno;
			close(fd);
			return plenum_error(PLENUM_EIO, "%s: cannot open: %s", name, strerror(e));
		}
	}
	*out = fd;
	return 0;
}

/* Sends the whole output to a stream target. */
static int send_stream(const plenum_atomic_file *af, const void *data, size_t len)
{
	char name[1200];
	int fd = -1, rc;
	describe(name, sizeof name, af->path, af->target);
	if (af->fd >= 0) {
		/* What the program printed before goes first. */
		FILE *s = af->fd == STDOUT_FILENO ? stdout : af->fd == STDERR_FILENO ? stderr : NULL;
		if (s && fflush(s) != 0)
			return plenum_error(PLENUM_EIO, "%s: write error: %s", name, strerror(errno));
		return send_fd(af->fd, data, len, name, 0);
	}
	if ((rc = open_stream(&fd, af->target, name)) < 0)
		return rc;
	rc = send_fd(fd, data, len, name, 1);
	if (close(fd) != 0 && rc == 0)
		rc = plenum_error(PLENUM_EIO, "%s: write error: %s", name, strerror(errno));
	return rc;
}

/* Closes af->f, checking the flush, the sync and the close. */
static int finish(plenum_atomic_file *af)
{
	char name[1200];
	int e = 0, bad;
	if (!af->f)
		return 0;
	bad = ferror(af->f);
	describe(name, sizeof name, af->path, af->target);
	if (af->kind == PLENUM_OUTPUT_STREAM) {
		e = fclose(af->f) != 0 || bad;
		af->f = NULL;
		return e ? plenum_error(PLENUM_ENOMEM, "%s: out of memory for the output", name) : 0;
	}
	if (fflush(af->f) != 0)
		e = errno;
	else if (!bad && fsync(fileno(af->f)) != 0)
		e = errno;
	if (fclose(af->f) != 0 && !e && !bad)
		e = errno;
	af->f = NULL;
	/* After an earlier failed write only the error flag is left: its
	 * errno is gone. */
	if (e)
		return plenum_error(PLENUM_EIO, "%s: write error: %s", name, strerror(e));
	return bad ? plenum_error(PLENUM_EIO, "%s: write error", name) : 0;
}

int plenum_atomic_flush(plenum_atomic_file *af)
{
	int rc = finish(af);
	if (rc < 0)
		plenum_atomic_abort(af);
	return rc;
}

int plenum_atomic_commit(plenum_atomic_file *af)
{
	char name[1200];
	int rc = plenum_atomic_flush(af);
	if (rc < 0)
		return rc;
	if (af->kind == PLENUM_OUTPUT_STREAM) {
		rc = send_stream(af, af->mem, af->mem_len);
	} else if (rename(af->tmp, af->target) != 0) {
		rc = plenum_error(PLENUM_EIO, "%s: cannot rename into place: %s",
		                  describe(name, sizeof name, af->path, af->target), strerror(errno));
		unlink(af->tmp);
	}
	release(af);
	return rc;
}

void plenum_atomic_abort(plenum_atomic_file *af)
{
	if (af->f)
		fclose(af->f);
	af->f = NULL;
	if (af->tmp)
		unlink(af->tmp);
	release(af);
}

int plenum_write_file_atomic(const char *path, const void *data, size_t len)
{
	plenum_atomic_file af;
	int rc = begin(&af, path, 0);
	if (rc < 0)
		return rc;
	if (af.kind == PLENUM_OUTPUT_STREAM) {
		rc = send_stream(&af, data, len);
		release(&af);
		return rc;
	}
	if (len && fwrite(data, 1, len, af.f) != len) {
		char name[1200];
		rc = plenum_error(PLENUM_EIO, "%s: write error: %s",
		                  describe(name, sizeof name, af.path, af.target), strerror(errno));
		plenum_atomic_abort(&af);
		return rc;
	}
	return plenum_atomic_commit(&af);
}
