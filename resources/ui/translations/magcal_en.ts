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
        <source>Connect the AHRS to calibrate, and the reference IMU if you have one, then choose what to do. Below it says which paths the connected devices allow.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>What to do</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calibrate with a reference IMU: fit the magnetometer, then train and validate a heading correction against the reference</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calibrate the magnetometer only (no reference): fit, validate on held-out samples, write; the heading pages are skipped</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Verify only: record, compare with the calibration the device holds, report keep or recalibrate; nothing is written</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>With the devices connected now:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>with a reference IMU</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>needs the AHRS and the reference streaming</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>needs the reference IMU streaming</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>magnetometer only</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>needs the AHRS streaming</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>verify only</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the AHRS protocol cannot report the calibration it holds (MAHRS can)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;small&gt;No reference IMU: heading can be predicted from the magnetometer fit, but no heading correction can be trained or checked against a true heading.&lt;/small&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#2ca02c&apos;&gt;Ready: %1. Press Next.&lt;/span&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the AHRS protocol cannot report the calibration it holds</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#d62728&apos;&gt;Cannot go on (%1): %2.&lt;/span&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>calibrate with a reference IMU</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>calibrate the magnetometer only</source>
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
        <source>Not saved: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Nothing was saved in %1: no file of this save is there, and files already there are unchanged. The wizard keeps its results.

%2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save to another folder...</source>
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
    <message>
        <source>Magnetometer only. Fit: %1. Held-out validation: %2%3. Write-back: %4. The heading pages were skipped: no reference IMU.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Verify only. Verdict: &lt;b&gt;%1&lt;/b&gt;. Nothing was written to the device; save the report.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Verify only. No verdict: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save the session and the report of the check.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save session and report (HTML, PDF, JSON)...</source>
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
    <name>magcal::ui::MagValidatePage</name>
    <message>
        <source>Write although validation failed (needs confirmation, recorded in the report)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Validate on held-out samples</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Without a reference IMU the calibration is checked on samples the fit never saw: the fit is repeated on 80 % of them and judged on the other 20 %. Nothing is written to the device before this page passes.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>before calibration (raw)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>after calibration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>|B| spread, held-out (std / mean)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>residual about the sphere, held-out RMS</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>heading error, level, RMS (predicted)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>heading noise of one reading (held-out)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>coverage of the sphere (all samples)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>samples (training / held-out)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The heading pages are skipped on this path: with no reference heading, no heading correction can be trained or judged. The heading figures here are predicted from the magnetometer alone (level unit, expected dip).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Write a calibration that failed validation?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The held-out check is outside its limits. Write it to the device anyway? The report will say so.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fitting %1 training samples and checking the held-out ones...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b style=&apos;color:#d62728&apos;&gt;The held-out check failed to run:&lt;/b&gt; %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (1 sigma)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 % of regions, gaps %2 %</source>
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
        <source> held-out residual %1 uT (training %2 uT), predicted heading error %3 deg (1 sigma; limits: residual %4 % of R, heading %5 deg).</source>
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
        <source>Training loss (network MSE relative to the error its first stage leaves)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>relative MSE (1 = first stage alone)</source>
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
    <name>magcal::ui::VerifyPage</name>
    <message>
        <source>Read the device again</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Verify the device&apos;s calibration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The calibration the device holds is read back and judged on the samples just recorded, against a fresh fit of them. Nothing is written to the device.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>stored on the device</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>fresh fit of these samples</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>hard iron b (uT)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>|B| R (uT)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>residual on these samples, RMS</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>heading difference, level, RMS</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>predicted heading error (1 sigma)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>samples</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b style=&apos;color:#d62728&apos;&gt;The AHRS is not connected.&lt;/b&gt; Reconnect it and read again.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reading the device&apos;s calibration and fitting %1 samples...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b style=&apos;color:#d62728&apos;&gt;The check failed:&lt;/b&gt; %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b style=&apos;color:#d62728&apos;&gt;The device&apos;s calibration could not be read:&lt;/b&gt; %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>none (factory state)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>(the comparison)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b style=&apos;color:#2ca02c&apos;&gt;KEEP&lt;/b&gt; the calibration the device holds.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b style=&apos;color:#d62728&apos;&gt;RECALIBRATE&lt;/b&gt;: the calibration the device holds no longer fits this unit.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b style=&apos;color:#b07000&apos;&gt;CANNOT TELL&lt;/b&gt;: these samples do not determine a calibration.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;br&gt;&lt;small&gt;Nothing was written to the device.&lt;/small&gt;</source>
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
    <message>
        <source> (magnetometer only: no heading correction without a reference)</source>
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
<context>
    <name>magcal::report::ReportText</name>
    <message>
        <source>not recorded</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PASS</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>FAIL</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>none (calibrated magnetometer)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>deviation table</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fourier series</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>neural network</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Magnetometer calibration certificate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Device</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calibration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Station</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Serial number</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Operator</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Firmware</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Site</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Protocol</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Date (UTC)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Port</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calibrated with</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Input file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Report made by</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Input SHA-256</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Report source</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>calibration wizard</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Verdict</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Overall: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No calibration was fitted.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Check</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Limit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Value</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Result</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Residual RMS</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt; %1 % of R</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sphere coverage</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>≥ %1 % of 100 regions</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Coverage gaps (MotionCal)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt; %1 % (warning)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>WARNING</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hard-iron 1σ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>≤ %1 % of R</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Predicted heading error (1σ)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>≤ %1°</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>|B| against the WMM</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>within %1 % of %2 µT</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fit verdict</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>all of the above</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> (overridden by the operator)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Heading validation (held-out blocks)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>RMS ≤ %1°, max ≤ %2°</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Write-back</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>read back equal</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reason: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Warning: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Before and after</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A calibration file does not store the samples it was fitted on, so no before/after charts are drawn. Make the report from the session file (or the wizard) to see them; the input is identified by its SHA-256 above.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This input stores no accepted samples, so no before/after charts are drawn.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>raw</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>calibrated</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>|B| of the %1 accepted samples, as deviation from its median: raw (input unit %2) and calibrated (%3).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>deviation of |B| from its median (%)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>samples</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1%2 projection</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Dashed circle: the fitted field strength R = %1 %2. Raw samples lie on an offset, tilted ellipsoid; calibrated samples should lie on the circle in every projection.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Heading against the reference</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No heading comparison: %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no reference was used</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>reference heading (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>heading error (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mean heading error of the held-out 1 s blocks in 30° bins of reference heading, per correction (%1 samples).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Correction</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Blocks</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>RMS (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Max |error| (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>95 % (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mean (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reference (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no data</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Table 1: corrected heading (°) at each reference heading (held-out blocks within ±15°).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Parameters (1σ)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Correction: calibrated = W · (raw − b); raw in %1, calibrated in %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Parameter</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hard iron b (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Soft iron W, row %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Figure</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Field strength R (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Residual RMS (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>std |B| before (%1) / after (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Samples</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Coverage (MotionCal gaps / variance / wobble / fit error)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Solver</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 iterations, %2; %3 samples down-weighted</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Physical parameters (error model)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The sensor error model G' = C_a C_d C_k C_b G0 + O + B_H: the ellipsoid gives the instrument's scale factors C_k and non-orthogonality C_d (from the upper-triangular correction U = Q W), and the total offset O' = O + B_H (zero bias and hard iron cannot be told apart without a second field).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Value ± 1σ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Scale factors kx, ky, kz</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Non-orthogonality α, β, γ (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Total offset O' = O + B_H (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Misalignment to the accelerometer (rotation vector, °)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Misalignment C_a</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not observable from the ellipsoid alone (needs the accelerometer's dip fit or a reference); rotation between U and W: %1°</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Method choice</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> (robust M-estimator)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Magnetometer model: %1%2, as requested.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Magnetometer model: %1%2, chosen by 5-fold cross-validation of the held-out residual.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Held-out RMS (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Training RMS</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Chosen</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Note</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>yes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Heading correction: %1, chosen on the validation blocks.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Failed: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Write-back to the device</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This input does not record a write-back (see the device's own log or the calibration history).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Nothing was written to the device.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Written and verified by reading back.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Write-back failed: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Step</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>What was done</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Previous calibration saved to %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MagCal calibration certificate · %1 · %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the session file stores the heading recording but not the held-out comparison the wizard computed; the wizard's own report shows it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no reference IMU was connected, so no heading comparison was made</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a calibration file holds the magnetometer fit only; heading is compared on a session with a reference IMU (wizard) or by magcal evaluate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no reference heading was recorded</source>
        <translation type="unfinished"></translation>
    </message>
</context>
</TS>
