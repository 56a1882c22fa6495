/*
 * A stand-in for Windows' bcryptprimitives.dll, which Wine 8 does not have: Rust's standard
 * library on Windows (the FMU's DLL and the test loader) takes its random bytes from
 * ProcessPrng there. Real Windows (10 and later) has the DLL; only the Wine tests ship this,
 * next to the loader. The bytes come from advapi32's RtlGenRandom (SystemFunction036).
 */
#include <windows.h>

BOOLEAN WINAPI SystemFunction036(PVOID buffer, ULONG length);

__declspec(dllexport) BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T length)
{
    while (length > 0) {
        ULONG chunk = length > 0x10000000 ? 0x10000000 : (ULONG)length;
        if (!SystemFunction036(data, chunk)) {
            return FALSE;
        }
        data += chunk;
        length -= chunk;
    }
    return TRUE;
}
