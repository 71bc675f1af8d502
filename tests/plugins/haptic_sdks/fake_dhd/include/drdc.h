/* A test fake of the Force Dimension robotic SDK's DRD C API (the calibration calls
 * plugins/device_dhd makes), declared from the public DRD reference. Not the vendor's header. */
#ifndef TELEOP_FAKE_DRDC_H
#define TELEOP_FAKE_DRDC_H

#include "dhdc.h"

#ifdef __cplusplus
extern "C" {
#endif

int drdOpen(void);
int drdOpenID(char ID);
int drdClose(char ID);
bool drdIsSupported(char ID);
bool drdIsInitialized(char ID);
int drdAutoInit(char ID);
int drdStop(bool frc, char ID);

#ifdef __cplusplus
}
#endif

#endif /* TELEOP_FAKE_DRDC_H */
