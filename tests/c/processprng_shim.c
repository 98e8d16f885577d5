/* Test set-up only: Debian's Wine 8 has no ProcessPrng in bcryptprimitives.dll, which Rust's
 * standard library calls on Windows (Windows 10 and later have it). This stand-in, placed
 * beside the harness and preferred with WINEDLLOVERRIDES=bcryptprimitives=n,b, forwards to
 * RtlGenRandom (advapi32 SystemFunction036). Real Windows never sees it. */
#include <windows.h>

typedef BOOLEAN(WINAPI *RtlGenRandomFn)(PVOID, ULONG);

__declspec(dllexport) BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T len) {
    static RtlGenRandomFn gen = NULL;
    if (!gen) {
        HMODULE advapi = LoadLibraryA("advapi32.dll");
        if (!advapi) return FALSE;
        gen = (RtlGenRandomFn)GetProcAddress(advapi, "SystemFunction036");
        if (!gen) return FALSE;
    }
    while (len > 0) {
        ULONG n = len > 0x7fffffff ? 0x7fffffff : (ULONG)len;
        if (!gen(data, n)) return FALSE;
        data += n;
        len -= n;
    }
    return TRUE;
}
