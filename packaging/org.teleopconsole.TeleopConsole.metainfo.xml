<?xml version="1.0" encoding="UTF-8"?>
<!-- AppStream metadata: https://www.freedesktop.org/software/appstream/docs/ -->
<component type="desktop-application">
  <id>org.teleopconsole.TeleopConsole</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>LicenseRef-proprietary</project_license>
  <name>Teleop Console</name>
  <summary>Haptic bilateral teleoperation of admittance-controlled robots</summary>
  <description>
    <p>
      Teleop Console drives a robot under admittance control from a haptic stylus, with a 1:1
      stylus to end-effector mapping, a tremor filter, per-axis saturation of the reference once
      the contact force exceeds a threshold, and force feedback either from the measured force or
      virtualised from the admittance motion error.
    </p>
    <p>
      Devices, controllers, feedback strategies and remote plants are plugins; scenarios are YAML
      files. A headless mode runs scenarios as fast as possible for batch work and continuous
      integration, and writes per-tick logs and the metrics of the method.
    </p>
  </description>
  <launchable type="desktop-id">teleop-console.desktop</launchable>
  <url type="homepage">https://example.invalid/teleop-console</url>
  <developer_name>The Teleop Console developers</developer_name>
  <categories>
    <category>Science</category>
    <category>Robotics</category>
  </categories>
  <keywords>
    <keyword>haptics</keyword>
    <keyword>teleoperation</keyword>
    <keyword>robot</keyword>
    <keyword>admittance control</keyword>
  </keywords>
  <provides>
    <binary>teleop-console</binary>
  </provides>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="@PROJECT_VERSION@" date="2026-12-14"/>
  </releases>
</component>
