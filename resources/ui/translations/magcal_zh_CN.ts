<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN">
<context>
    <name>magcal::ui::CalibrationWizard</name>
    <message>
        <source>Calibration wizard</source>
        <translation>校准向导</translation>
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
        <translation>立即结束采集</translation>
    </message>
    <message>
        <source>Reconnect AHRS</source>
        <translation>重新连接 AHRS</translation>
    </message>
    <message>
        <source>2. Collect</source>
        <translation>2. 采集</translation>
    </message>
    <message>
        <source>Rotate the unit slowly through every orientation. Red regions of the sphere have no samples yet, yellow one, green enough.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b style=&apos;color:#d62728&apos;&gt;AHRS %1.&lt;/b&gt; The %2 samples collected so far are kept; reconnect to go on.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%v of %m samples</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b&gt;%1&lt;/b&gt; samples accepted (minimum spacing %2 uT). Start rotating the unit.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b&gt;%1&lt;/b&gt; samples accepted (spacing %2 uT)&lt;br&gt;coverage %3 % of 100 regions&lt;br&gt;gaps %4 (limit 15 %)&lt;br&gt;variance %5 (limit 4.5 %)&lt;br&gt;wobble %6 (limit 4 %)&lt;br&gt;fit error %7 (limit 5 %)&lt;br&gt;rough |B| %8 uT</source>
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
</context>
<context>
    <name>magcal::ui::ConnectPage</name>
    <message>
        <source>AHRS under calibration</source>
        <translation>待校准的 AHRS</translation>
    </message>
    <message>
        <source>Reference IMU</source>
        <translation>参考 IMU</translation>
    </message>
    <message>
        <source>1. Connect</source>
        <translation>1. 连接</translation>
    </message>
    <message>
        <source>Choose the AHRS to calibrate and the reference IMU. Both must deliver data before the wizard goes on.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Use the simulated devices</source>
        <translation>使用模拟设备</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>AHRS</source>
        <translation>AHRS</translation>
    </message>
    <message>
        <source>Reference</source>
        <translation>参考</translation>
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
        <translation>未连接</translation>
    </message>
    <message>
        <source>connecting</source>
        <translation>正在连接</translation>
    </message>
    <message>
        <source>connected, no data</source>
        <translation>已连接，无数据</translation>
    </message>
    <message>
        <source>connected, streaming</source>
        <translation>已连接，数据流正常</translation>
    </message>
    <message>
        <source>connected, checksum errors</source>
        <translation>已连接，校验和错误</translation>
    </message>
    <message>
        <source>device lost (unplugged?)</source>
        <translation>设备丢失（已拔出？）</translation>
    </message>
    <message>
        <source>Connect</source>
        <translation>连接</translation>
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
        <translation>重新列出串口</translation>
    </message>
    <message>
        <source>Protocol</source>
        <translation>协议</translation>
    </message>
    <message>
        <source>Port</source>
        <translation>端口</translation>
    </message>
    <message>
        <source>Baud</source>
        <translation>波特率</translation>
    </message>
    <message>
        <source>State</source>
        <translation>状态</translation>
    </message>
    <message>
        <source>Rate</source>
        <translation>速率</translation>
    </message>
    <message>
        <source>Errors</source>
        <translation>错误</translation>
    </message>
    <message>
        <source>Simulated devices</source>
        <translation>模拟设备</translation>
    </message>
    <message>
        <source>Disconnect</source>
        <translation>断开</translation>
    </message>
    <message>
        <source>%1 Hz, %2 samples</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 checksum, %2 lost frames</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>magcal::ui::FinishPage</name>
    <message>
        <source>8. Finish</source>
        <translation>8. 完成</translation>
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
        <translation>操作员</translation>
    </message>
    <message>
        <source>Location</source>
        <translation>地点</translation>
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
        <source>Fit: %1. Heading validation: %2%3. Write-back: %4.</source>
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
</context>
<context>
    <name>magcal::ui::FitPage</name>
    <message>
        <source>Residuals |W(m - b)| - R</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>sample</source>
        <translation>样本</translation>
    </message>
    <message>
        <source>residual (uT)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <source>Fit again</source>
        <translation>重新拟合</translation>
    </message>
    <message>
        <source>Continue although the verdict failed (recorded in the report)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show calibrated samples on their sphere</source>
        <translation>在球面上显示校准后的样本</translation>
    </message>
    <message>
        <source>3. Fit</source>
        <translation>3. 拟合</translation>
    </message>
    <message>
        <source>The automatic model choice by cross-validation, refined by a maximum-likelihood fit; the ellipsoid is drawn over the raw samples.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>residual</source>
        <translation>残差</translation>
    </message>
    <message>
        <source>model</source>
        <translation>模型</translation>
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
        <translation>选用</translation>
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
        <translation>是</translation>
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
</context>
<context>
    <name>magcal::ui::HeadingDataPage</name>
    <message>
        <source>Start recording</source>
        <translation>开始记录</translation>
    </message>
    <message>
        <source>Heading while recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>time (s)</source>
        <translation>时间 (s)</translation>
    </message>
    <message>
        <source>heading (deg)</source>
        <translation>航向 (度)</translation>
    </message>
    <message>
        <source>4. Heading data</source>
        <translation>4. 航向数据</translation>
    </message>
    <message>
        <source>Record the AHRS and the reference together while the unit turns through every heading: walk with 90 deg turns, or step a turntable.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Walk with turns</source>
        <translation>带转弯的步行</translation>
    </message>
    <message>
        <source>Turntable steps</source>
        <translation>转台分步</translation>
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
        <translation>参考</translation>
    </message>
    <message>
        <source>Motion</source>
        <translation>运动方式</translation>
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
        <translation>停止记录</translation>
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
        <translation>重新记录</translation>
    </message>
    <message>
        <source>Aligning the streams and running the attitude filter...</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>magcal::ui::LiveDashboard</name>
    <message>
        <source>Field magnitude |B|</source>
        <translation>磁场强度 |B|</translation>
    </message>
    <message>
        <source>time (s)</source>
        <translation>时间 (s)</translation>
    </message>
    <message>
        <source>|B| (uT)</source>
        <translation>|B| (uT)</translation>
    </message>
    <message>
        <source>Dip angle</source>
        <translation>磁倾角</translation>
    </message>
    <message>
        <source>dip (deg)</source>
        <translation>倾角 (度)</translation>
    </message>
    <message>
        <source>Heading</source>
        <translation>航向</translation>
    </message>
    <message>
        <source>heading (deg)</source>
        <translation>航向 (度)</translation>
    </message>
    <message>
        <source>Heading error (AHRS - reference)</source>
        <translation>航向误差（AHRS − 参考）</translation>
    </message>
    <message>
        <source>error (deg)</source>
        <translation>误差 (度)</translation>
    </message>
    <message>
        <source>Heading error against heading</source>
        <translation>航向误差随航向变化</translation>
    </message>
    <message>
        <source>reference heading (deg)</source>
        <translation>参考航向 (度)</translation>
    </message>
    <message>
        <source>calibrated |B|</source>
        <translation>校准后 |B|</translation>
    </message>
    <message>
        <source>expected (WMM)</source>
        <translation>期望值 (WMM)</translation>
    </message>
    <message>
        <source>dip</source>
        <translation>倾角</translation>
    </message>
    <message>
        <source>AHRS (calibrated)</source>
        <translation>AHRS（校准后）</translation>
    </message>
    <message>
        <source>reference</source>
        <translation>参考</translation>
    </message>
    <message>
        <source>error</source>
        <translation>误差</translation>
    </message>
    <message>
        <source>|B| and dip</source>
        <translation>|B| 与倾角</translation>
    </message>
    <message>
        <source>Error vs heading</source>
        <translation>误差-航向</translation>
    </message>
    <message>
        <source> s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>n</source>
        <translation>数量</translation>
    </message>
    <message>
        <source>mean (deg)</source>
        <translation>均值 (度)</translation>
    </message>
    <message>
        <source>RMS (deg)</source>
        <translation>均方根 (度)</translation>
    </message>
    <message>
        <source>Heading error binned by reference heading (bin centres)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Statistics window</source>
        <translation>统计窗口</translation>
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
</context>
<context>
    <name>magcal::ui::MainWindow</name>
    <message>
        <source>AHRS under calibration</source>
        <translation>待校准的 AHRS</translation>
    </message>
    <message>
        <source>Reference IMU</source>
        <translation>参考 IMU</translation>
    </message>
    <message>
        <source>MagCal Workstation</source>
        <translation>MagCal 磁力计校准工作站</translation>
    </message>
    <message>
        <source>Devices</source>
        <translation>设备</translation>
    </message>
    <message>
        <source>%1 lost: samples so far are kept; press Connect to reconnect</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>AHRS</source>
        <translation>AHRS</translation>
    </message>
    <message>
        <source>Reference</source>
        <translation>参考</translation>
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
        <translation>文件(&amp;F)</translation>
    </message>
    <message>
        <source>&amp;Open calibration...</source>
        <translation>打开校准文件(&amp;O)...</translation>
    </message>
    <message>
        <source>&amp;Save calibration...</source>
        <translation>保存校准文件(&amp;S)...</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>退出(&amp;Q)</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>视图(&amp;V)</translation>
    </message>
    <message>
        <source>&amp;Reset 3-D view</source>
        <translation>重置三维视图(&amp;R)</translation>
    </message>
    <message>
        <source>Ellipsoid as &amp;wireframe</source>
        <translation>椭球显示为线框(&amp;W)</translation>
    </message>
    <message>
        <source>Show &amp;calibrated samples</source>
        <translation>显示校准后的样本(&amp;C)</translation>
    </message>
    <message>
        <source>&amp;Clear samples</source>
        <translation>清除样本(&amp;C)</translation>
    </message>
    <message>
        <source>&amp;Tools</source>
        <translation>工具(&amp;T)</translation>
    </message>
    <message>
        <source>Calibration &amp;wizard...</source>
        <translation>校准向导(&amp;W)...</translation>
    </message>
    <message>
        <source>&amp;Preferences...</source>
        <translation>首选项(&amp;P)...</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>帮助(&amp;H)</translation>
    </message>
    <message>
        <source>&amp;About MagCal Workstation</source>
        <translation>关于 MagCal 工作站(&amp;A)</translation>
    </message>
    <message>
        <source>from the wizard</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>About MagCal Workstation</source>
        <translation>关于 MagCal 工作站</translation>
    </message>
    <message>
        <source>&lt;b&gt;MagCal Workstation %1&lt;/b&gt;&lt;p&gt;Magnetometer calibration and heading correction for micro-AHRS units: ellipsoid fit with uncertainty, BP network for residual heading error, validation before write-back.&lt;/p&gt;</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>magcal::ui::TrainPage</name>
    <message>
        <source>Training loss (mean squared correction error)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>epoch</source>
        <translation>轮次</translation>
    </message>
    <message>
        <source>MSE (deg^2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <source>Train again</source>
        <translation>重新训练</translation>
    </message>
    <message>
        <source>5. Train</source>
        <translation>5. 训练</translation>
    </message>
    <message>
        <source>A BP network learns the heading error the ellipsoid fit leaves; it is compared with the deviation table and with no correction on held-out time blocks.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>training</source>
        <translation>训练集</translation>
    </message>
    <message>
        <source>validation</source>
        <translation>验证集</translation>
    </message>
    <message>
        <source>method</source>
        <translation>方法</translation>
    </message>
    <message>
        <source>held-out RMS (deg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>held-out max |error| (deg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>per-sample RMS (deg)</source>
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
        <source>Trained %1 epochs (%2): training MSE %3, validation MSE %4 deg^2. Held out: %5 test samples of %6 (train %7, validation %8).</source>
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
        <translation>参考航向 (度)</translation>
    </message>
    <message>
        <source>error (deg)</source>
        <translation>误差 (度)</translation>
    </message>
    <message>
        <source>Write although validation failed (needs confirmation, recorded in the report)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>6. Validate</source>
        <translation>6. 验证</translation>
    </message>
    <message>
        <source>Held-out data only, in the layout of the paper&apos;s Table 1. Nothing is written to the device before this page passes.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no correction</source>
        <translation>无校正</translation>
    </message>
    <message>
        <source>chosen correction</source>
        <translation>选用的校正</translation>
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
        <source>The held-out heading error is outside the limits. Write it to the device anyway? The report will say so.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 chosen correction &lt;b&gt;%2&lt;/b&gt;: held-out RMS %3 deg (limit %4), max %5 deg (limit %6); without correction RMS %7 deg, max %8 deg.</source>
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
</context>
<context>
    <name>magcal::ui::WritePage</name>
    <message>
        <source>Write calibration to the device</source>
        <translation>将校准写入设备</translation>
    </message>
    <message>
        <source>7. Write</source>
        <translation>7. 写入</translation>
    </message>
    <message>
        <source>Stage the calibration, read it back, compare, then commit. On any failure the device keeps its previous calibration, which is also saved to a file first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>written</source>
        <translation>写入值</translation>
    </message>
    <message>
        <source>read back</source>
        <translation>读回值</translation>
    </message>
    <message>
        <source>difference</source>
        <translation>差值</translation>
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
</context>
<context>
    <name>magcal::ui::main</name>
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
