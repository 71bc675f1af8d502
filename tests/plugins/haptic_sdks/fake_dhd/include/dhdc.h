/* A test fake of the Force Dimension haptic SDK's DHD C API: the calls plugins/device_dhd
 * makes, declared from the public DHD reference (names, argument types, return conventions: >= 0
 * success, -1 error with dhdErrorGetLast(); positions in m, forces in N, the device's base frame
 * x towards the user, y right, z up). Written for Teleop Console's tests; it is not the vendor's
 * header (which adds default device IDs; the adapter always passes the ID). The adapter uses
 * only the names of the constants, so the values below need not match the vendor's.
 * tests/plugins/haptic_sdks/fake_dhd_control.h scripts the fake device. */
#ifndef TELEOP_FAKE_DHDC_H
#define TELEOP_FAKE_DHDC_H

#ifdef __cplusplus
extern "C" {
#else
#include <stdbool.h>
#endif

#define DHD_ON 1
#define DHD_OFF 0
#define DHD_MAX_BUTTONS 32
#define DHD_MOTOR_SATURATED 2 /* positive return of dhdSetForce: a motor saturated */

/* Device types (dhdGetSystemType). */
#define DHD_DEVICE_NONE 0
#define DHD_DEVICE_DELTA3 63
#define DHD_DEVICE_OMEGA3 33
#define DHD_DEVICE_OMEGA33 34
#define DHD_DEVICE_OMEGA33_LEFT 36
#define DHD_DEVICE_OMEGA331 35
#define DHD_DEVICE_OMEGA331_LEFT 37
#define DHD_DEVICE_FALCON 60
#define DHD_DEVICE_SIGMA331 104
#define DHD_DEVICE_SIGMA331_LEFT 105

/* Error codes (dhdErrorGetLast). */
#define DHD_NO_ERROR 0
#define DHD_ERROR 1
#define DHD_ERROR_COM 2
#define DHD_ERROR_NO_DRIVER_FOUND 4
#define DHD_ERROR_NO_DEVICE_FOUND 5
#define DHD_ERROR_NOT_AVAILABLE 6
#define DHD_ERROR_TIMEOUT 7
#define DHD_ERROR_DEVICE_NOT_READY 12
#define DHD_ERROR_DEVICE_IN_USE 20

int dhdOpen(void);
int dhdOpenID(char ID);
int dhdClose(char ID);
int dhdGetSystemType(char ID);
const char* dhdGetSystemName(char ID);
bool dhdHasWrist(char ID);
int dhdEnableForce(unsigned char val, char ID);
double dhdGetMaxForce(char ID); /* negative: no limit set */
int dhdSetMaxForce(double f, char ID);
int dhdGetPosition(double* px, double* py, double* pz, char ID);
int dhdGetOrientationFrame(double matrix[3][3], char ID);
unsigned int dhdGetButtonMask(char ID);
int dhdSetForce(double fx, double fy, double fz, char ID);
int dhdErrorGetLast(void);
const char* dhdErrorGetLastStr(void);
const char* dhdErrorGetStr(int error);

#ifdef __cplusplus
}
#endif

#endif /* TELEOP_FAKE_DHDC_H */
