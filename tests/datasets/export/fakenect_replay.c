/* A small libfreenect program, as a user would write against a real Kinect: it takes depth
 * frames through libfreenect_sync (11-bit, 640x480) and writes each one to OUT_DIR/<device
 * timestamp>.raw (614400 bytes, native uint16). Run under `fakenect RECORDING fakenect_replay
 * OUT_DIR COUNT LAST_TIMESTAMP`: it stops after COUNT frames or at the frame stamped
 * LAST_TIMESTAMP (the sync wrapper keeps only the newest frame, so a slow reader may skip one).
 * An alarm ends it if the stream stalls. */
#include <libfreenect_sync.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

int main(int argc, char** argv) {
  if (argc != 4) {
    fprintf(stderr, "usage: fakenect_replay OUT_DIR COUNT LAST_TIMESTAMP\n");
    return 2;
  }
  const char* out_dir = argv[1];
  const long count = strtol(argv[2], NULL, 10);
  const unsigned long last = strtoul(argv[3], NULL, 10);
  alarm(30);
  for (long i = 0; i < count; ++i) {
    void* data = NULL;
    uint32_t timestamp = 0;
    if (freenect_sync_get_depth(&data, &timestamp, 0, FREENECT_DEPTH_11BIT) != 0) {
      fprintf(stderr, "freenect_sync_get_depth failed\n");
      return 1;
    }
    char path[4096];
    snprintf(path, sizeof(path), "%s/%u.raw", out_dir, (unsigned)timestamp);
    FILE* f = fopen(path, "wb");
    if (f == NULL || fwrite(data, 2, 640 * 480, f) != 640 * 480 || fclose(f) != 0) {
      fprintf(stderr, "cannot write %s\n", path);
      return 1;
    }
    if (timestamp == last) break;
  }
  /* Exit without freenect_sync_stop: fakenect's run loop has already ended with the recording. */
  _exit(0);
}
