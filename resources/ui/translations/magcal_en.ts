<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en">
<context>
    <name>magcal::ui::CalibrationWizard</name>
    <message>
        <source>Calibration wizard</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>magcal::ui::CollectPage</name>
    <message>
        <source>front</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>back</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>right side</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>left side</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>bottom</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>top</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Finish collection now</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reconnect AHRS</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>2. Collect</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rotate the unit slowly through every orientation. Red regions of the sphere have no samples yet, yellow one, green enough.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b style=&apos;color:#2ca02c&apos;&gt;Coverage target reached.&lt;/b&gt; Press Next to fit.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b&gt;Turn next:&lt;/b&gt; point the unit&apos;s %1 toward the field (north, %2 deg below the horizon); the red regions are missing.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Every region has samples; keep rotating until %1 samples are accepted.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Too few samples</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>At least 40 samples are needed for any fit; %1 so far.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%p % of the target count</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>disconnected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>closed (not connected)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b style=&apos;color:#d62728&apos;&gt;AHRS %1 at %2, %3 samples kept.&lt;/b&gt; Reconnect to go on; the count continues from %3.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#2ca02c&apos;&gt;AHRS reconnected at %1; collection resumed at %2 samples.&lt;/span&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>AHRS: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>AHRS: </source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Accepted &lt;b&gt;%1&lt;/b&gt; spaced samples (target %2, minimum spacing %3 uT). Start rotating the unit.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Accepted &lt;b&gt;%1&lt;/b&gt; spaced samples (target %2) - coverage &lt;b&gt;%3 %&lt;/b&gt; of regions, gaps %4 (limit %5 %)&lt;br&gt;&lt;small&gt;spacing %6 uT; variance %7 (limit 4.5 %), wobble %8 (limit 4 %), fit error %9 (limit 5 %), rough |B| %10 uT&lt;/small&gt;</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>magcal::ui::ConnectPage</name>
    <message>
        <source>AHRS under calibration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reference IMU</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>1. Connect</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose the AHRS to calibrate and the reference IMU. Both must deliver data before the wizard goes on.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Use the simulated devices</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>AHRS</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reference</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#2ca02c&apos;&gt;Both devices deliver data. Press Next.&lt;/span&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#d62728&apos;&gt;Cannot go on: %1.&lt;/span&gt;</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>magcal::ui::DevicePanel</name>
    <message>
        <source>disconnected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>connecting</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>connected, no data</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>connected, streaming</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>connected, checksum errors</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>device lost (unplugged?)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connect</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MAHRS (own binary)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Xsens MT (MTData2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MotionCal / Adafruit (Raw:)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>NMEA 0183 (HDT/HDG)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>List serial ports again</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Protocol</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Port</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Baud</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>State</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Errors</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Simulated devices</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Disconnect</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 Hz, %2 samples</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 checksum, %2 lost frames</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>replay of %1 finished</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>replay of %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>magcal::ui::DeviceSession</name>
    <message>
        <source>not in the recording</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>magcal::ui::FinishPage</name>
    <message>
        <source>8. Finish</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save the calibration file and the session, and export the report.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save calibration, session and report (HTML, PDF, JSON)...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Operator</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Location</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Folder for the calibration and the report</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Saving failed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>pass</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>fail</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> (overridden)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b style=&apos;color:#2ca02c&apos;&gt;written and verified&lt;/b&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b&gt;not written&lt;/b&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Saved:
%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fit: %1. Heading validation: %2 (correction: %5)%3. Write-back: %4.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>magcal::ui::FitPage</name>
    <message>
        <source>sample</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fit again</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Continue although the verdict failed (recorded in the report)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show calibrated samples on their sphere</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>3. Fit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The automatic model choice by cross-validation, refined by a maximum-likelihood fit; the ellipsoid is drawn over the raw samples.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>residual</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>held-out RMS (uT)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>train RMS (uT)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>chosen</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fitting %1 samples in the background...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b style=&apos;color:#d62728&apos;&gt;Fit failed:&lt;/b&gt; %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>yes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b style=&apos;color:#2ca02c&apos;&gt;PASS&lt;/b&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b style=&apos;color:#d62728&apos;&gt;FAIL&lt;/b&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> model %1, residual RMS %2 uT (%3 %), |B| %4 uT, predicted heading error %5 deg (1 sigma)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;br&gt;&lt;span style=&apos;color:#b07000&apos;&gt;warning: collection was finished before the coverage target&lt;/span&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Residuals |W(m - b)| - R (uT)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>uT</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>magcal::ui::HeadingDataPage</name>
    <message>
        <source>Start recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Heading while recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>time (s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>heading (deg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>4. Heading data</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Walk with turns</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Turntable steps</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>samples</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>AHRS (calibrated, magnetic)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>reference</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Motion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Heading-bin coverage (reference heading, 30 deg bins):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b style=&apos;color:#d62728&apos;&gt;Cannot use this recording:&lt;/b&gt; %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b&gt;%1 s recorded&lt;/b&gt;, %2 AHRS and %3 reference samples. Time offset between the streams: %4 ms (correlation %5, confidence %6%7).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>, not valid: no offset applied</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stop recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%v of %m s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recording... turn through every heading.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Record again</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Aligning the streams and running the attitude filter...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Record the AHRS and the reference while the unit turns through every heading: turntable steps of 30 deg, or a walk with turns.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>magcal::ui::History</name>
    <message>
        <source>Recorded in the calibration history as record %1 (%2).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not recorded in the calibration history: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>magcal::ui::HistoryView</name>
    <message>
        <source>recorded (UTC)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hard iron and field strength</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>hard iron (uT)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Heading error figures</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>heading error (deg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Roll back to the selected calibration...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calibration history</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Database: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Date (UTC)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Kind</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Operator</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Station</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Verdict</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Residual</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>|B|</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hard iron (x, y, z)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Write-back</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>|B| (uT)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>hard iron x</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>hard iron y</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>hard iron z</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>predicted error</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>RMS against reference</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>max against reference</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Device (serial)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No calibrations recorded yet.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 record(s) in the history.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No history to show: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>(no serial)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>pass</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>fail</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Select the record whose calibration to restore.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This calibration did not pass validation: it is never written.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connect the AHRS first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Roll back</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Write the calibration of record %1 (%2) to %3? The device&apos;s present calibration is replaced once the written one reads back correctly.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Writing record %1 to the device...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>recorded as record %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not recorded: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b style=&apos;color:#2ca02c&apos;&gt;Rolled back to record %1: written and verified&lt;/b&gt;; %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b style=&apos;color:#d62728&apos;&gt;Rollback failed (%1):&lt;/b&gt; %2. The device keeps its previous calibration; %3.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>magcal::ui::LiveDashboard</name>
    <message>
        <source>Field magnitude |B|</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>time (s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>|B| (uT)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Dip angle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>dip (deg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Heading</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>heading (deg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Heading error (AHRS - reference)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>error (deg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Heading error against heading</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>reference heading (deg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>calibrated |B|</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected (WMM)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>dip</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>AHRS (calibrated)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>reference</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>error</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>|B| and dip</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Error vs heading</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>n</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mean (deg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>RMS (deg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Heading error binned by reference heading (bin centres)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Statistics window</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>none (identity)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calibration: %1. Hard iron (%2, %3, %4) %5, R = %6 %5</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b&gt;Heading error over the last %1 s&lt;/b&gt;: mean %2 deg, RMS %3 deg, max %4 deg (%5 paired samples)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Record...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Record both raw streams into a crash-safe recording file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Replay...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Play a recording back into the dashboard instead of the devices</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>real time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>4x</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>16x</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>as fast as possible</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Replay speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recorded &lt;b&gt;%1&lt;/b&gt;: AHRS %2 samples, reference %3 samples (%4 s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recording %1 cannot be read back: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stop recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b style=&apos;color:#d62728&apos;&gt;&amp;#9679; Recording&lt;/b&gt; to &lt;b&gt;%1&lt;/b&gt;: AHRS %2, reference %3 samples</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Replay of &lt;b&gt;%1&lt;/b&gt; finished: AHRS %2, reference %3 samples</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b style=&apos;color:#1f77b4&apos;&gt;&amp;#9654; Replaying&lt;/b&gt; &lt;b&gt;%1&lt;/b&gt;: AHRS %2, reference %3 samples</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Record both streams to</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MagCal recordings (*.magrec)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot record</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Replay a recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MagCal recordings (*.magrec);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot replay</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>magcal::ui::MainWindow</name>
    <message>
        <source>AHRS under calibration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reference IMU</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MagCal Workstation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Devices</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 lost: samples so far are kept; press Connect to reconnect</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>AHRS</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reference</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ready. Choose devices on the left, or Tools &gt; Calibration wizard.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Demo: simulated AHRS and reference IMU. Tools &gt; Calibration wizard (Ctrl+W) walks through a calibration.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Reset 3-D view</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ellipsoid as &amp;wireframe</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show &amp;calibrated samples</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Clear samples</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Tools</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calibration &amp;wizard...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Preferences...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;About MagCal Workstation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>from the wizard</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>About MagCal Workstation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b&gt;MagCal Workstation %1&lt;/b&gt;&lt;p&gt;Magnetometer calibration and heading correction for micro-AHRS units: ellipsoid fit with uncertainty, BP network for residual heading error, validation before write-back.&lt;/p&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Open session...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Save session...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open &amp;calibration...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save c&amp;alibration...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Session saved to %1 (%2 samples, %3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>with calibration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no calibration yet</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>session %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Session %1: %2 samples, %3 heading samples%4. Tools &gt; Calibration wizard continues from the fit.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>, calibration applied</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MagCal sessions (*.json);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot open the session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Nothing was changed.

%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MagCal sessions (*.json)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot save the session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open calibration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calibration files (*.json)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calibration %1 applied to the live view</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot open the calibration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save calibration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot save the calibration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Preferences saved; a new language applies to windows opened from now on.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>World magnetic model unavailable: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;History...</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>magcal::ui::PreferencesDialog</name>
    <message>
        <source>Preferences</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> deg</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Site latitude</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Site longitude</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Site altitude</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Language</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A SQLite file, or a PostgreSQL connection string (postgresql://user@host/db or host=... dbname=...) for a history several stations share. Empty: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>History database</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Station name</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>magcal::ui::TrainPage</name>
    <message>
        <source>epoch</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Train again</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>5. Train</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>training</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>method</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>epoch %v of at most %m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Training in the background...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b style=&apos;color:#d62728&apos;&gt;Training stopped:&lt;/b&gt; %1. Press &quot;Train again&quot; to retry.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Training loss (correction MSE relative to the uncorrected error)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>relative MSE (1 = uncorrected)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A BP network learns the heading error the ellipsoid fit leaves; it is compared with the deviation table and with no correction on held-out time blocks (validation blocks choose, test blocks judge).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>validation RMS (deg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>test RMS (deg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>test max |error| (deg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>test per-sample RMS (deg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>early-stopping blocks</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Trained %1 epochs (%2): relative MSE %3 on training, %4 on the early-stopping blocks. Samples: %6 in all, %7 train, %9 early stopping (both from the training blocks), %8 validation (choose), %5 test (judge). %10.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>magcal::ui::ValidatePage</name>
    <message>
        <source>Held-out heading error against reference heading</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>reference heading (deg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>error (deg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Write although validation failed (needs confirmation, recorded in the report)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>6. Validate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no correction</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> deg</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Limit, RMS of 1 s block means</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Limit, max |error| of block means</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Write a calibration that failed validation?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b style=&apos;color:#2ca02c&apos;&gt;PASS&lt;/b&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b style=&apos;color:#d62728&apos;&gt;FAIL&lt;/b&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>deviation table</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>dev. table</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>none</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The correction is chosen on the validation blocks and judged on the separate test blocks. Nothing is written to the device before this page passes.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>method</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>validation RMS
(chooses)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>test RMS
(judges)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>test max
|error|</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>chosen</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>heading
(deg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>N
(blocks)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mean</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>RMS</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>max</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A correction must beat none by</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Held-out test blocks by 30 deg bin of reference heading: 1 s block means of the error (deg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The held-out heading error is outside the limits or worse than no correction. Write it to the device anyway? The report will say so.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no held-out data in this bin</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>yes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> (chosen)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> chosen: &lt;b&gt;%1&lt;/b&gt;; on the test blocks RMS %2 deg, max %3 deg (limits %4 / %5 deg); no correction RMS %6 deg, max %7 deg.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>magcal::ui::WritePage</name>
    <message>
        <source>Write calibration to the device</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>7. Write</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stage the calibration, read it back, compare, then commit. On any failure the device keeps its previous calibration, which is also saved to a file first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>written</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>read back</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>difference</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>hard iron x (uT)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>hard iron y (uT)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>hard iron z (uT)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>soft iron W%1%2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>|B| R (uT)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ready to write the %1 calibration%2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> and the heading network</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b style=&apos;color:#d62728&apos;&gt;Validation has not passed: nothing can be written.&lt;/b&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b style=&apos;color:#d62728&apos;&gt;The AHRS is not connected.&lt;/b&gt; Reconnect it and write again.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Writing...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>previous calibration could not be read: %1
</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>previous calibration saved to %1
</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>n/a</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b style=&apos;color:#2ca02c&apos;&gt;Written and verified.&lt;/b&gt; Active generation %1; the read-back matches what was sent.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b style=&apos;color:#d62728&apos;&gt;Write failed (%1):&lt;/b&gt; %2. The device keeps its previous calibration.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>; the chosen deviation table has no place on the device and goes into the calibration file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>; validation chose no heading correction</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>Magnetometer calibration workstation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open on the simulated AHRS and reference IMU.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>User interface language.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
</TS>
