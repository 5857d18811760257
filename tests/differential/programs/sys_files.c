// File and directory system calls (unlink, rename, mkdir, rmdir, chdir, access, getdents64,
// truncate, ftruncate, fsync) through the libc functions that make them: mkdtemp, tmpfile,
// remove, opendir/readdir. Prints only what does not depend on the host (no temporary names),
// so the output is compared byte for byte with qemu-ppc's.
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static void report(const char* what, int r) {
  printf("%-28s %s\n", what, r == 0 ? "ok" : strerror(errno));
}

static long file_size(const char* path) {
  struct stat st;
  return stat(path, &st) == 0 ? (long)st.st_size : -1;
}

static int by_name(const void* a, const void* b) {
  return strcmp(*(char* const*)a, *(char* const*)b);
}

// readdir's order is the file system's: sort the names before printing.
static void list(const char* dir) {
  DIR* d = opendir(dir);
  if (!d) {
    printf("opendir %s: %s\n", dir, strerror(errno));
    return;
  }
  char* names[16];
  int n = 0;
  struct dirent* e;
  while ((e = readdir(d)) && n < 16) names[n++] = strdup(e->d_name);
  closedir(d);
  qsort(names, n, sizeof names[0], by_name);
  printf("listing %s:", dir);
  for (int i = 0; i < n; ++i) {
    printf(" %s", names[i]);
    free(names[i]);
  }
  printf("\n");
}

static void write_file(const char* path, const char* text) {
  FILE* f = fopen(path, "w");
  if (!f) {
    printf("fopen %s: %s\n", path, strerror(errno));
    return;
  }
  fputs(text, f);
  fflush(f);
  report("fsync", fsync(fileno(f)));
  fclose(f);
}

int main(void) {
  char dir[] = "/tmp/rp-sys-files-XXXXXX";
  if (!mkdtemp(dir)) {
    printf("mkdtemp: %s\n", strerror(errno));
    return 1;
  }
  printf("mkdtemp ok\n");
  report("chdir into it", chdir(dir));
  char cwd[256];
  printf("getcwd is the new folder: %s\n",
         getcwd(cwd, sizeof cwd) && !strcmp(cwd, dir) ? "yes" : "no");
  report("mkdir sub", mkdir("sub", 0755));
  report("mkdir sub again", mkdir("sub", 0755));
  write_file("a.txt", "hello, directory\n");
  write_file("sub/b.txt", "0123456789");
  report("access a.txt R_OK", access("a.txt", R_OK));
  report("access missing F_OK", access("missing", F_OK));
  list(".");
  list("sub");
  report("rename a.txt -> c.txt", rename("a.txt", "c.txt"));
  report("rename missing", rename("a.txt", "d.txt"));
  list(".");
  report("truncate c.txt to 5", truncate("c.txt", 5));
  printf("size after truncate: %ld\n", file_size("c.txt"));
  int fd = open("c.txt", O_RDWR);
  report("ftruncate to 3", ftruncate(fd, 3));
  report("ftruncate to 4096", ftruncate(fd, 4096));
  close(fd);
  printf("size after ftruncate: %ld\n", file_size("c.txt"));
  report("rmdir sub (not empty)", rmdir("sub"));
  report("unlink sub/b.txt", unlink("sub/b.txt"));
  report("unlink sub/b.txt again", unlink("sub/b.txt"));
  report("rmdir sub", rmdir("sub"));
  report("remove c.txt", remove("c.txt"));
  FILE* t = tmpfile();
  printf("tmpfile: %s\n", t ? "ok" : strerror(errno));
  if (t) {
    fputs("scratch", t);
    rewind(t);
    char buf[16] = {0};
    printf("tmpfile reads back: %s\n", fgets(buf, sizeof buf, t) ? buf : "(nothing)");
    fclose(t);
  }
  list(".");
  report("chdir ..", chdir(".."));
  report("remove the folder", remove(dir));
  report("chdir into removed", chdir(dir));
  return 0;
}
