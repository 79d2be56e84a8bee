/* Stand-in for libOSMesa.so.8 on the GPU machine (its real one pulls 180 MB of LLVM): the bench and the tests run
   there never render; a context request fails cleanly. */
#include <stddef.h>
void* OSMesaCreateContextAttribs(const int* attribs, void* share) { (void)attribs; (void)share; return NULL; }
void OSMesaDestroyContext(void* ctx) { (void)ctx; }
void* OSMesaGetProcAddress(const char* name) { (void)name; return NULL; }
unsigned char OSMesaMakeCurrent(void* ctx, void* buffer, int type, int width, int height) {
  (void)ctx; (void)buffer; (void)type; (void)width; (void)height; return 0;
}
