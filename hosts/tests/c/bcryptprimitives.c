/* TEST-ONLY stand-in for Windows' bcryptprimitives.dll under wine 8.0, which lacks it:
 * Rust's std imports ProcessPrng from it. Forwards to BCryptGenRandom (wine has bcrypt).
 * scripts/wine-run.sh builds it into target/wine/ and puts it on WINEPATH; it is never
 * part of an FMU (real Windows 10 and later have the DLL).
 */
#include <windows.h>
#include <bcrypt.h>

__declspec(dllexport) BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T size) {
    while (size > 0) {
        ULONG chunk = size > 0x40000000 ? 0x40000000 : (ULONG)size;
        if (BCryptGenRandom(NULL, data, chunk, BCRYPT_USE_SYSTEM_PREFERRED_RNG) != 0) {
            return FALSE;
        }
        data += chunk;
        size -= chunk;
    }
    return TRUE;
}
