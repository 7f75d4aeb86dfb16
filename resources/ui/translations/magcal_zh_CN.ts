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
        <translation>前端</translation>
    </message>
    <message>
        <source>back</source>
        <translation>后端</translation>
    </message>
    <message>
        <source>right side</source>
        <translation>右侧</translation>
    </message>
    <message>
        <source>left side</source>
        <translation>左侧</translation>
    </message>
    <message>
        <source>bottom</source>
        <translation>底面</translation>
    </message>
    <message>
        <source>top</source>
        <translation>顶面</translation>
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
        <translation>缓慢地将设备转过所有姿态。球面上红色区域尚无样本，黄色区域只有一个，绿色区域已足够。</translation>
    </message>
    <message>
        <source>&lt;b style=&apos;color:#2ca02c&apos;&gt;Coverage target reached.&lt;/b&gt; Press Next to fit.</source>
        <translation>&lt;b style=&apos;color:#2ca02c&apos;&gt;已达到覆盖目标。&lt;/b&gt;按“下一步”进行拟合。</translation>
    </message>
    <message>
        <source>&lt;b&gt;Turn next:&lt;/b&gt; point the unit&apos;s %1 toward the field (north, %2 deg below the horizon); the red regions are missing.</source>
        <translation>&lt;b&gt;下一步转向：&lt;/b&gt;将设备的%1指向磁场方向（北方，水平面以下 %2 度）；红色区域尚缺样本。</translation>
    </message>
    <message>
        <source>Every region has samples; keep rotating until %1 samples are accepted.</source>
        <translation>所有区域都已有样本；请继续旋转，直到接受 %1 个样本。</translation>
    </message>
    <message>
        <source>Too few samples</source>
        <translation>样本太少</translation>
    </message>
    <message>
        <source>At least 40 samples are needed for any fit; %1 so far.</source>
        <translation>任何拟合都至少需要 40 个样本；目前只有 %1 个。</translation>
    </message>
    <message>
        <source>%p % of the target count</source>
        <translation>已达目标数量的 %p %</translation>
    </message>
    <message>
        <source>disconnected</source>
        <translation>断开连接</translation>
    </message>
    <message>
        <source>closed (not connected)</source>
        <translation>已关闭（未连接）</translation>
    </message>
    <message>
        <source>&lt;b style=&apos;color:#d62728&apos;&gt;AHRS %1 at %2, %3 samples kept.&lt;/b&gt; Reconnect to go on; the count continues from %3.</source>
        <translation>&lt;b style=&apos;color:#d62728&apos;&gt;AHRS 于 %2 %1，已保留 %3 个样本。&lt;/b&gt;重新连接后继续；计数从 %3 接着累计。</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#2ca02c&apos;&gt;AHRS reconnected at %1; collection resumed at %2 samples.&lt;/span&gt;</source>
        <translation>&lt;span style=&apos;color:#2ca02c&apos;&gt;AHRS 已于 %1 重新连接；采集从 %2 个样本处继续。&lt;/span&gt;</translation>
    </message>
    <message>
        <source>AHRS: %1</source>
        <translation>AHRS：%1</translation>
    </message>
    <message>
        <source>AHRS: </source>
        <translation>AHRS：</translation>
    </message>
    <message>
        <source>Accepted &lt;b&gt;%1&lt;/b&gt; spaced samples (target %2, minimum spacing %3 uT). Start rotating the unit.</source>
        <translation>已接受 &lt;b&gt;%1&lt;/b&gt; 个间隔样本（目标 %2，最小间隔 %3 uT）。请开始旋转设备。</translation>
    </message>
    <message>
        <source>Accepted &lt;b&gt;%1&lt;/b&gt; spaced samples (target %2) - coverage &lt;b&gt;%3 %&lt;/b&gt; of regions, gaps %4 (limit %5 %)&lt;br&gt;&lt;small&gt;spacing %6 uT; variance %7 (limit 4.5 %), wobble %8 (limit 4 %), fit error %9 (limit 5 %), rough |B| %10 uT&lt;/small&gt;</source>
        <translation>已接受 &lt;b&gt;%1&lt;/b&gt; 个间隔样本（目标 %2）- 区域覆盖率 &lt;b&gt;%3 %&lt;/b&gt;，空缺 %4（限值 %5 %）&lt;br&gt;&lt;small&gt;间隔 %6 uT；方差 %7（限值 4.5 %），摆动 %8（限值 4 %），拟合误差 %9（限值 5 %），粗估 |B| %10 uT&lt;/small&gt;</translation>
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
        <source>Use the simulated devices</source>
        <translation>使用模拟设备</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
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
        <source>Connect the AHRS to calibrate, and the reference IMU if you have one, then choose what to do. Below it says which paths the connected devices allow.</source>
        <translation>连接待校准的 AHRS，如有参考 IMU 也一并连接，然后选择要做的事。下方说明已连接的设备允许哪些流程。</translation>
    </message>
    <message>
        <source>What to do</source>
        <translation>要做的事</translation>
    </message>
    <message>
        <source>Calibrate with a reference IMU: fit the magnetometer, then train and validate a heading correction against the reference</source>
        <translation>使用参考 IMU 校准：拟合磁力计，然后对照参考训练并验证航向修正</translation>
    </message>
    <message>
        <source>Calibrate the magnetometer only (no reference): fit, validate on held-out samples, write; the heading pages are skipped</source>
        <translation>仅校准磁力计（无参考）：拟合、用留出样本验证、写入；跳过航向页面</translation>
    </message>
    <message>
        <source>Verify only: record, compare with the calibration the device holds, report keep or recalibrate; nothing is written</source>
        <translation>仅验证：记录数据，与设备中保存的校准比较，报告“保留”或“重新校准”；不写入任何内容</translation>
    </message>
    <message>
        <source>With the devices connected now:</source>
        <translation>以当前连接的设备：</translation>
    </message>
    <message>
        <source>with a reference IMU</source>
        <translation>使用参考 IMU</translation>
    </message>
    <message>
        <source>needs the AHRS and the reference streaming</source>
        <translation>需要 AHRS 和参考 IMU 都在输出数据</translation>
    </message>
    <message>
        <source>needs the reference IMU streaming</source>
        <translation>需要参考 IMU 在输出数据</translation>
    </message>
    <message>
        <source>magnetometer only</source>
        <translation>仅磁力计</translation>
    </message>
    <message>
        <source>needs the AHRS streaming</source>
        <translation>需要 AHRS 在输出数据</translation>
    </message>
    <message>
        <source>verify only</source>
        <translation>仅验证</translation>
    </message>
    <message>
        <source>the AHRS protocol cannot report the calibration it holds (MAHRS can)</source>
        <translation>该 AHRS 协议无法读出其保存的校准（MAHRS 可以）</translation>
    </message>
    <message>
        <source>&lt;small&gt;No reference IMU: heading can be predicted from the magnetometer fit, but no heading correction can be trained or checked against a true heading.&lt;/small&gt;</source>
        <translation>&lt;small&gt;没有参考 IMU：航向误差只能由磁力计拟合预测，无法训练航向修正，也无法对照真实航向检验。&lt;/small&gt;</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#2ca02c&apos;&gt;Ready: %1. Press Next.&lt;/span&gt;</source>
        <translation>&lt;span style=&apos;color:#2ca02c&apos;&gt;就绪：%1。请按“下一步”。&lt;/span&gt;</translation>
    </message>
    <message>
        <source>the AHRS protocol cannot report the calibration it holds</source>
        <translation>该 AHRS 协议无法读出其保存的校准</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#d62728&apos;&gt;Cannot go on (%1): %2.&lt;/span&gt;</source>
        <translation>&lt;span style=&apos;color:#d62728&apos;&gt;无法继续（%1）：%2。&lt;/span&gt;</translation>
    </message>
    <message>
        <source>calibrate with a reference IMU</source>
        <translation>使用参考 IMU 校准</translation>
    </message>
    <message>
        <source>calibrate the magnetometer only</source>
        <translation>仅校准磁力计</translation>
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
        <translation>MAHRS（自有二进制协议）</translation>
    </message>
    <message>
        <source>Xsens MT (MTData2)</source>
        <translation>Xsens MT（MTData2）</translation>
    </message>
    <message>
        <source>MotionCal / Adafruit (Raw:)</source>
        <translation>MotionCal / Adafruit（Raw:）</translation>
    </message>
    <message>
        <source>NMEA 0183 (HDT/HDG)</source>
        <translation>NMEA 0183（HDT/HDG）</translation>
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
        <translation>%1 Hz，%2 个样本</translation>
    </message>
    <message>
        <source>%1 checksum, %2 lost frames</source>
        <translation>校验和错误 %1，丢帧 %2</translation>
    </message>
    <message>
        <source>replay of %1 finished</source>
        <translation>%1 回放完毕</translation>
    </message>
    <message>
        <source>replay of %1</source>
        <translation>正在回放 %1</translation>
    </message>
</context>
<context>
    <name>magcal::ui::DeviceSession</name>
    <message>
        <source>not in the recording</source>
        <translation>不在记录中</translation>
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
        <translation>保存校准文件和会话，并导出报告。</translation>
    </message>
    <message>
        <source>Save calibration, session and report (HTML, PDF, JSON)...</source>
        <translation>保存校准、会话和报告（HTML、PDF、JSON）...</translation>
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
        <translation>校准和报告的保存文件夹</translation>
    </message>
    <message>
        <source>Saving failed</source>
        <translation>保存失败</translation>
    </message>
    <message>
        <source>Not saved: %1</source>
        <translation>未保存：%1</translation>
    </message>
    <message>
        <source>Nothing was saved in %1: no file of this save is there, and files already there are unchanged. The wizard keeps its results.

%2</source>
        <translation>%1 中未保存任何文件：本次保存的文件都不在那里，原有文件保持不变。向导保留其结果。

%2</translation>
    </message>
    <message>
        <source>Save to another folder...</source>
        <translation>保存到其他文件夹...</translation>
    </message>
    <message>
        <source>pass</source>
        <translation>通过</translation>
    </message>
    <message>
        <source>fail</source>
        <translation>未通过</translation>
    </message>
    <message>
        <source> (overridden)</source>
        <translation>（已强制放行）</translation>
    </message>
    <message>
        <source>&lt;b style=&apos;color:#2ca02c&apos;&gt;written and verified&lt;/b&gt;</source>
        <translation>&lt;b style=&apos;color:#2ca02c&apos;&gt;已写入并验证&lt;/b&gt;</translation>
    </message>
    <message>
        <source>&lt;b&gt;not written&lt;/b&gt;</source>
        <translation>&lt;b&gt;未写入&lt;/b&gt;</translation>
    </message>
    <message>
        <source>Saved:
%1</source>
        <translation>已保存：
%1</translation>
    </message>
    <message>
        <source>Fit: %1. Heading validation: %2 (correction: %5)%3. Write-back: %4.</source>
        <translation>拟合：%1。航向验证：%2（校正方法：%5）%3。写回：%4。</translation>
    </message>
    <message>
        <source>Magnetometer only. Fit: %1. Held-out validation: %2%3. Write-back: %4. The heading pages were skipped: no reference IMU.</source>
        <translation>仅磁力计。拟合：%1。留出样本验证：%2%3。写回：%4。已跳过航向页面：没有参考 IMU。</translation>
    </message>
    <message>
        <source>Verify only. Verdict: &lt;b&gt;%1&lt;/b&gt;. Nothing was written to the device; save the report.</source>
        <translation>仅验证。结论：&lt;b&gt;%1&lt;/b&gt;。未向设备写入任何内容；请保存报告。</translation>
    </message>
    <message>
        <source>Verify only. No verdict: %1</source>
        <translation>仅验证。无结论：%1</translation>
    </message>
    <message>
        <source>Save the session and the report of the check.</source>
        <translation>保存会话和检验报告。</translation>
    </message>
    <message>
        <source>Save session and report (HTML, PDF, JSON)...</source>
        <translation>保存会话和报告（HTML、PDF、JSON）……</translation>
    </message>
    <message>
        <source>Export calibration...</source>
        <translation>导出校准...</translation>
    </message>
    <message>
        <source>Write the calibration for ArduPilot, PX4, a MotionCal board, C or MATLAB</source>
        <translation>将校准写成 ArduPilot、PX4、MotionCal 板、C 或 MATLAB 可用的格式</translation>
    </message>
    <message>
        <source>the wizard&apos;s fit</source>
        <translation>向导的拟合结果</translation>
    </message>
</context>
<context>
    <name>magcal::ui::FitPage</name>
    <message>
        <source>sample</source>
        <translation>样本</translation>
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
        <translation>判定未通过仍继续（将记入报告）</translation>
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
        <translation>通过交叉验证自动选择模型，再用最大似然拟合精化；椭球绘制在原始样本之上。</translation>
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
        <translation>留出数据均方根 (uT)</translation>
    </message>
    <message>
        <source>train RMS (uT)</source>
        <translation>训练均方根 (uT)</translation>
    </message>
    <message>
        <source>chosen</source>
        <translation>选用</translation>
    </message>
    <message>
        <source>Fitting %1 samples in the background...</source>
        <translation>正在后台拟合 %1 个样本...</translation>
    </message>
    <message>
        <source>&lt;b style=&apos;color:#d62728&apos;&gt;Fit failed:&lt;/b&gt; %1</source>
        <translation>&lt;b style=&apos;color:#d62728&apos;&gt;拟合失败：&lt;/b&gt;%1</translation>
    </message>
    <message>
        <source>yes</source>
        <translation>是</translation>
    </message>
    <message>
        <source>&lt;b style=&apos;color:#2ca02c&apos;&gt;PASS&lt;/b&gt;</source>
        <translation>&lt;b style=&apos;color:#2ca02c&apos;&gt;通过&lt;/b&gt;</translation>
    </message>
    <message>
        <source>&lt;b style=&apos;color:#d62728&apos;&gt;FAIL&lt;/b&gt;</source>
        <translation>&lt;b style=&apos;color:#d62728&apos;&gt;未通过&lt;/b&gt;</translation>
    </message>
    <message>
        <source> model %1, residual RMS %2 uT (%3 %), |B| %4 uT, predicted heading error %5 deg (1 sigma)</source>
        <translation> 模型 %1，残差均方根 %2 uT（%3 %），|B| %4 uT，预测航向误差 %5 度（1 sigma）</translation>
    </message>
    <message>
        <source>&lt;br&gt;&lt;span style=&apos;color:#b07000&apos;&gt;warning: collection was finished before the coverage target&lt;/span&gt;</source>
        <translation>&lt;br&gt;&lt;span style=&apos;color:#b07000&apos;&gt;警告：采集在达到覆盖目标之前被结束&lt;/span&gt;</translation>
    </message>
    <message>
        <source>Residuals |W(m - b)| - R (uT)</source>
        <translation>残差 |W(m - b)| - R (uT)</translation>
    </message>
    <message>
        <source>uT</source>
        <translation>uT</translation>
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
        <translation>记录期间的航向</translation>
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
        <source>Walk with turns</source>
        <translation>带转弯的步行</translation>
    </message>
    <message>
        <source>Turntable steps</source>
        <translation>转台分步</translation>
    </message>
    <message>
        <source>samples</source>
        <translation>样本</translation>
    </message>
    <message>
        <source>AHRS (calibrated, magnetic)</source>
        <translation>AHRS（校准后，磁航向）</translation>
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
        <translation>航向区间覆盖（参考航向，每 30 度一个区间）：</translation>
    </message>
    <message>
        <source>&lt;b style=&apos;color:#d62728&apos;&gt;Cannot use this recording:&lt;/b&gt; %1</source>
        <translation>&lt;b style=&apos;color:#d62728&apos;&gt;无法使用此记录：&lt;/b&gt;%1</translation>
    </message>
    <message>
        <source>&lt;b&gt;%1 s recorded&lt;/b&gt;, %2 AHRS and %3 reference samples. Time offset between the streams: %4 ms (correlation %5, confidence %6%7).</source>
        <translation>&lt;b&gt;已记录 %1 s&lt;/b&gt;，AHRS 样本 %2 个，参考样本 %3 个。两数据流的时间偏移：%4 ms（相关系数 %5，置信度 %6%7）。</translation>
    </message>
    <message>
        <source>, not valid: no offset applied</source>
        <translation>，无效：未应用偏移</translation>
    </message>
    <message>
        <source>Stop recording</source>
        <translation>停止记录</translation>
    </message>
    <message>
        <source>%v of %m s</source>
        <translation>%v / %m s</translation>
    </message>
    <message>
        <source>Recording... turn through every heading.</source>
        <translation>正在记录... 请转过所有航向。</translation>
    </message>
    <message>
        <source>Record again</source>
        <translation>重新记录</translation>
    </message>
    <message>
        <source>Aligning the streams and running the attitude filter...</source>
        <translation>正在对齐数据流并运行姿态滤波器...</translation>
    </message>
    <message>
        <source>Record the AHRS and the reference while the unit turns through every heading: turntable steps of 30 deg, or a walk with turns.</source>
        <translation>在设备转过所有航向的同时记录 AHRS 和参考设备：转台以 30 度步进，或带转弯的步行。</translation>
    </message>
</context>
<context>
    <name>magcal::ui::History</name>
    <message>
        <source>Recorded in the calibration history as record %1 (%2).</source>
        <translation>已记入校准历史，记录号 %1（%2）。</translation>
    </message>
    <message>
        <source>Not recorded in the calibration history: %1</source>
        <translation>未记入校准历史：%1</translation>
    </message>
</context>
<context>
    <name>magcal::ui::HistoryView</name>
    <message>
        <source>recorded (UTC)</source>
        <translation>记录时间 (UTC)</translation>
    </message>
    <message>
        <source>Hard iron and field strength</source>
        <translation>硬铁与磁场强度</translation>
    </message>
    <message>
        <source>hard iron (uT)</source>
        <translation>硬铁 (uT)</translation>
    </message>
    <message>
        <source>Heading error figures</source>
        <translation>航向误差指标</translation>
    </message>
    <message>
        <source>heading error (deg)</source>
        <translation>航向误差（度）</translation>
    </message>
    <message>
        <source>Roll back to the selected calibration...</source>
        <translation>回滚到所选校准...</translation>
    </message>
    <message>
        <source>Calibration history</source>
        <translation>校准历史</translation>
    </message>
    <message>
        <source>Database: %1</source>
        <translation>数据库：%1</translation>
    </message>
    <message>
        <source>Date (UTC)</source>
        <translation>日期 (UTC)</translation>
    </message>
    <message>
        <source>Kind</source>
        <translation>类型</translation>
    </message>
    <message>
        <source>Operator</source>
        <translation>操作员</translation>
    </message>
    <message>
        <source>Station</source>
        <translation>工位</translation>
    </message>
    <message>
        <source>Model</source>
        <translation>型号</translation>
    </message>
    <message>
        <source>Verdict</source>
        <translation>结论</translation>
    </message>
    <message>
        <source>Residual</source>
        <translation>残差</translation>
    </message>
    <message>
        <source>|B|</source>
        <translation>|B|</translation>
    </message>
    <message>
        <source>Hard iron (x, y, z)</source>
        <translation>硬铁 (x, y, z)</translation>
    </message>
    <message>
        <source>Write-back</source>
        <translation>写回</translation>
    </message>
    <message>
        <source>|B| (uT)</source>
        <translation>|B| (uT)</translation>
    </message>
    <message>
        <source>hard iron x</source>
        <translation>硬铁 x</translation>
    </message>
    <message>
        <source>hard iron y</source>
        <translation>硬铁 y</translation>
    </message>
    <message>
        <source>hard iron z</source>
        <translation>硬铁 z</translation>
    </message>
    <message>
        <source>predicted error</source>
        <translation>预测误差</translation>
    </message>
    <message>
        <source>RMS against reference</source>
        <translation>相对参考的 RMS</translation>
    </message>
    <message>
        <source>max against reference</source>
        <translation>相对参考的最大值</translation>
    </message>
    <message>
        <source>Device (serial)</source>
        <translation>设备（序列号）</translation>
    </message>
    <message>
        <source>No calibrations recorded yet.</source>
        <translation>尚无校准记录。</translation>
    </message>
    <message>
        <source>%1 record(s) in the history.</source>
        <translation>历史中共有 %1 条记录。</translation>
    </message>
    <message>
        <source>No history to show: %1</source>
        <translation>没有可显示的历史：%1</translation>
    </message>
    <message>
        <source>(no serial)</source>
        <translation>（无序列号）</translation>
    </message>
    <message>
        <source>pass</source>
        <translation>通过</translation>
    </message>
    <message>
        <source>fail</source>
        <translation>未通过</translation>
    </message>
    <message>
        <source>Select the record whose calibration to restore.</source>
        <translation>请选择要恢复其校准的记录。</translation>
    </message>
    <message>
        <source>This calibration did not pass validation: it is never written.</source>
        <translation>此校准未通过验证，不会被写入设备。</translation>
    </message>
    <message>
        <source>Connect the AHRS first.</source>
        <translation>请先连接 AHRS。</translation>
    </message>
    <message>
        <source>Roll back</source>
        <translation>回滚</translation>
    </message>
    <message>
        <source>Write the calibration of record %1 (%2) to %3? The device&apos;s present calibration is replaced once the written one reads back correctly.</source>
        <translation>将记录 %1（%2）的校准写入 %3？只有写入的校准回读正确后，才会替换设备当前的校准。</translation>
    </message>
    <message>
        <source>Writing record %1 to the device...</source>
        <translation>正在将记录 %1 写入设备...</translation>
    </message>
    <message>
        <source>recorded as record %1</source>
        <translation>已记录为记录 %1</translation>
    </message>
    <message>
        <source>not recorded: %1</source>
        <translation>未记录：%1</translation>
    </message>
    <message>
        <source>&lt;b style=&apos;color:#2ca02c&apos;&gt;Rolled back to record %1: written and verified&lt;/b&gt;; %2.</source>
        <translation>&lt;b style=&apos;color:#2ca02c&apos;&gt;已回滚到记录 %1：已写入并验证&lt;/b&gt;；%2。</translation>
    </message>
    <message>
        <source>&lt;b style=&apos;color:#d62728&apos;&gt;Rollback failed (%1):&lt;/b&gt; %2. The device keeps its previous calibration; %3.</source>
        <translation>&lt;b style=&apos;color:#d62728&apos;&gt;回滚失败（%1）：&lt;/b&gt;%2。设备保留原有校准；%3。</translation>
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
        <translation> s</translation>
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
        <translation>按参考航向分区间的航向误差（区间中心）</translation>
    </message>
    <message>
        <source>Statistics window</source>
        <translation>统计窗口</translation>
    </message>
    <message>
        <source>none (identity)</source>
        <translation>无（恒等）</translation>
    </message>
    <message>
        <source>Calibration: %1. Hard iron (%2, %3, %4) %5, R = %6 %5</source>
        <translation>校准：%1。硬铁 (%2, %3, %4) %5，R = %6 %5</translation>
    </message>
    <message>
        <source>&lt;b&gt;Heading error over the last %1 s&lt;/b&gt;: mean %2 deg, RMS %3 deg, max %4 deg (%5 paired samples)</source>
        <translation>&lt;b&gt;最近 %1 s 的航向误差&lt;/b&gt;：均值 %2 度，均方根 %3 度，最大 %4 度（%5 个配对样本）</translation>
    </message>
    <message>
        <source>Record...</source>
        <translation>记录...</translation>
    </message>
    <message>
        <source>Record both raw streams into a crash-safe recording file</source>
        <translation>将两路原始数据流记录到防崩溃的记录文件中</translation>
    </message>
    <message>
        <source>Replay...</source>
        <translation>回放...</translation>
    </message>
    <message>
        <source>Play a recording back into the dashboard instead of the devices</source>
        <translation>用记录文件代替设备回放到仪表板</translation>
    </message>
    <message>
        <source>real time</source>
        <translation>实时</translation>
    </message>
    <message>
        <source>4x</source>
        <translation>4 倍速</translation>
    </message>
    <message>
        <source>16x</source>
        <translation>16 倍速</translation>
    </message>
    <message>
        <source>as fast as possible</source>
        <translation>尽可能快</translation>
    </message>
    <message>
        <source>Replay speed</source>
        <translation>回放速度</translation>
    </message>
    <message>
        <source>Recorded &lt;b&gt;%1&lt;/b&gt;: AHRS %2 samples, reference %3 samples (%4 s)</source>
        <translation>已记录 &lt;b&gt;%1&lt;/b&gt;：AHRS %2 个样本，参考 %3 个样本（%4 s）</translation>
    </message>
    <message>
        <source>Recording %1 cannot be read back: %2</source>
        <translation>记录 %1 无法读回：%2</translation>
    </message>
    <message>
        <source>Stop recording</source>
        <translation>停止记录</translation>
    </message>
    <message>
        <source>&lt;b style=&apos;color:#d62728&apos;&gt;&amp;#9679; Recording&lt;/b&gt; to &lt;b&gt;%1&lt;/b&gt;: AHRS %2, reference %3 samples</source>
        <translation>&lt;b style=&apos;color:#d62728&apos;&gt;&amp;#9679; 正在记录&lt;/b&gt;到 &lt;b&gt;%1&lt;/b&gt;：AHRS %2 个，参考 %3 个样本</translation>
    </message>
    <message>
        <source>Replay of &lt;b&gt;%1&lt;/b&gt; finished: AHRS %2, reference %3 samples</source>
        <translation>&lt;b&gt;%1&lt;/b&gt; 回放完毕：AHRS %2 个，参考 %3 个样本</translation>
    </message>
    <message>
        <source>&lt;b style=&apos;color:#1f77b4&apos;&gt;&amp;#9654; Replaying&lt;/b&gt; &lt;b&gt;%1&lt;/b&gt;: AHRS %2, reference %3 samples</source>
        <translation>&lt;b style=&apos;color:#1f77b4&apos;&gt;&amp;#9654; 正在回放&lt;/b&gt; &lt;b&gt;%1&lt;/b&gt;：AHRS %2 个，参考 %3 个样本</translation>
    </message>
    <message>
        <source>Not recording</source>
        <translation>未在记录</translation>
    </message>
    <message>
        <source>Record both streams to</source>
        <translation>将两路数据流记录到</translation>
    </message>
    <message>
        <source>MagCal recordings (*.magrec)</source>
        <translation>MagCal 记录文件 (*.magrec)</translation>
    </message>
    <message>
        <source>Cannot record</source>
        <translation>无法记录</translation>
    </message>
    <message>
        <source>Replay a recording</source>
        <translation>回放记录</translation>
    </message>
    <message>
        <source>MagCal recordings (*.magrec);;All files (*)</source>
        <translation>MagCal 记录文件 (*.magrec);;所有文件 (*)</translation>
    </message>
    <message>
        <source>Cannot replay</source>
        <translation>无法回放</translation>
    </message>
</context>
<context>
    <name>magcal::ui::MagValidatePage</name>
    <message>
        <source>Write although validation failed (needs confirmation, recorded in the report)</source>
        <translation>验证未通过仍写入（需要确认，并记入报告）</translation>
    </message>
    <message>
        <source>Validate on held-out samples</source>
        <translation>用留出样本验证</translation>
    </message>
    <message>
        <source>Without a reference IMU the calibration is checked on samples the fit never saw: the fit is repeated on 80 % of them and judged on the other 20 %. Nothing is written to the device before this page passes.</source>
        <translation>没有参考 IMU 时，用拟合从未见过的样本检验校准：用 80 % 的样本重新拟合，在其余 20 % 上评判。本页通过之前不会向设备写入任何内容。</translation>
    </message>
    <message>
        <source>before calibration (raw)</source>
        <translation>校准前（原始）</translation>
    </message>
    <message>
        <source>after calibration</source>
        <translation>校准后</translation>
    </message>
    <message>
        <source>|B| spread, held-out (std / mean)</source>
        <translation>|B| 离散度，留出样本（标准差 / 均值）</translation>
    </message>
    <message>
        <source>residual about the sphere, held-out RMS</source>
        <translation>相对球面的残差，留出样本 RMS</translation>
    </message>
    <message>
        <source>heading error, level, RMS (predicted)</source>
        <translation>航向误差，水平，RMS（预测）</translation>
    </message>
    <message>
        <source>heading noise of one reading (held-out)</source>
        <translation>单次读数的航向噪声（留出样本）</translation>
    </message>
    <message>
        <source>coverage of the sphere (all samples)</source>
        <translation>球面覆盖（全部样本）</translation>
    </message>
    <message>
        <source>samples (training / held-out)</source>
        <translation>样本（训练 / 留出）</translation>
    </message>
    <message>
        <source>The heading pages are skipped on this path: with no reference heading, no heading correction can be trained or judged. The heading figures here are predicted from the magnetometer alone (level unit, expected dip).</source>
        <translation>此流程跳过航向页面：没有参考航向，就无法训练或评判航向修正。此处的航向数值仅由磁力计预测（设备水平，按预期磁倾角）。</translation>
    </message>
    <message>
        <source>Write a calibration that failed validation?</source>
        <translation>写入未通过验证的校准？</translation>
    </message>
    <message>
        <source>The held-out check is outside its limits. Write it to the device anyway? The report will say so.</source>
        <translation>留出样本检验超出限值。仍要写入设备吗？报告会注明这一点。</translation>
    </message>
    <message>
        <source>Fitting %1 training samples and checking the held-out ones...</source>
        <translation>正在拟合 %1 个训练样本并检验留出样本……</translation>
    </message>
    <message>
        <source>&lt;b style=&apos;color:#d62728&apos;&gt;The held-out check failed to run:&lt;/b&gt; %1</source>
        <translation>&lt;b style=&apos;color:#d62728&apos;&gt;留出样本检验无法运行：&lt;/b&gt;%1</translation>
    </message>
    <message>
        <source>%1 (1 sigma)</source>
        <translation>%1（1 sigma）</translation>
    </message>
    <message>
        <source>%1 % of regions, gaps %2 %</source>
        <translation>区域的 %1 %，空缺 %2 %</translation>
    </message>
    <message>
        <source>&lt;b style=&apos;color:#2ca02c&apos;&gt;PASS&lt;/b&gt;</source>
        <translation>&lt;b style=&apos;color:#2ca02c&apos;&gt;通过&lt;/b&gt;</translation>
    </message>
    <message>
        <source>&lt;b style=&apos;color:#d62728&apos;&gt;FAIL&lt;/b&gt;</source>
        <translation>&lt;b style=&apos;color:#d62728&apos;&gt;未通过&lt;/b&gt;</translation>
    </message>
    <message>
        <source> held-out residual %1 uT (training %2 uT), predicted heading error %3 deg (1 sigma; limits: residual %4 % of R, heading %5 deg).</source>
        <translation> 留出样本残差 %1 uT（训练 %2 uT），预测航向误差 %3 度（1 sigma；限值：残差为 R 的 %4 %，航向 %5 度）。</translation>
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
        <translation>%1 连接丢失：已采集的样本均保留；按“连接”重新连接</translation>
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
        <translation>就绪。请在左侧选择设备，或使用 工具 &gt; 校准向导。</translation>
    </message>
    <message>
        <source>Demo: simulated AHRS and reference IMU. Tools &gt; Calibration wizard (Ctrl+W) walks through a calibration.</source>
        <translation>演示：模拟的 AHRS 和参考 IMU。工具 &gt; 校准向导 (Ctrl+W) 可完整演示一次校准。</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>文件(&amp;F)</translation>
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
        <translation>来自向导</translation>
    </message>
    <message>
        <source>About MagCal Workstation</source>
        <translation>关于 MagCal 工作站</translation>
    </message>
    <message>
        <source>&lt;b&gt;MagCal Workstation %1&lt;/b&gt;&lt;p&gt;Magnetometer calibration and heading correction for micro-AHRS units: ellipsoid fit with uncertainty, BP network for residual heading error, validation before write-back.&lt;/p&gt;</source>
        <translation>&lt;b&gt;MagCal 磁力计校准工作站 %1&lt;/b&gt;&lt;p&gt;用于微型 AHRS 的磁力计校准和航向校正：带不确定度的椭球拟合、用于残余航向误差的 BP 神经网络、写回前的验证。&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&amp;Open session...</source>
        <translation>打开会话(&amp;O)...</translation>
    </message>
    <message>
        <source>&amp;Save session...</source>
        <translation>保存会话(&amp;S)...</translation>
    </message>
    <message>
        <source>Open &amp;calibration...</source>
        <translation>打开校准(&amp;C)...</translation>
    </message>
    <message>
        <source>Save c&amp;alibration...</source>
        <translation>保存校准(&amp;A)...</translation>
    </message>
    <message>
        <source>Session saved to %1 (%2 samples, %3)</source>
        <translation>会话已保存到 %1（%2 个样本，%3）</translation>
    </message>
    <message>
        <source>with calibration</source>
        <translation>含校准</translation>
    </message>
    <message>
        <source>no calibration yet</source>
        <translation>尚无校准</translation>
    </message>
    <message>
        <source>session %1</source>
        <translation>会话 %1</translation>
    </message>
    <message>
        <source>Session %1: %2 samples, %3 heading samples%4. Tools &gt; Calibration wizard continues from the fit.</source>
        <translation>会话 %1：%2 个样本，%3 个航向样本%4。工具 &gt; 校准向导 将从拟合步骤继续。</translation>
    </message>
    <message>
        <source>, calibration applied</source>
        <translation>，已应用校准</translation>
    </message>
    <message>
        <source>Open session</source>
        <translation>打开会话</translation>
    </message>
    <message>
        <source>MagCal sessions (*.json);;All files (*)</source>
        <translation>MagCal 会话 (*.json);;所有文件 (*)</translation>
    </message>
    <message>
        <source>Cannot open the session</source>
        <translation>无法打开会话</translation>
    </message>
    <message>
        <source>Nothing was changed.

%1</source>
        <translation>未做任何更改。

%1</translation>
    </message>
    <message>
        <source>Save session</source>
        <translation>保存会话</translation>
    </message>
    <message>
        <source>MagCal sessions (*.json)</source>
        <translation>MagCal 会话 (*.json)</translation>
    </message>
    <message>
        <source>Cannot save the session</source>
        <translation>无法保存会话</translation>
    </message>
    <message>
        <source>Open calibration</source>
        <translation>打开校准</translation>
    </message>
    <message>
        <source>Calibration files (*.json)</source>
        <translation>校准文件 (*.json)</translation>
    </message>
    <message>
        <source>Calibration %1 applied to the live view</source>
        <translation>校准 %1 已应用到实时视图</translation>
    </message>
    <message>
        <source>Cannot open the calibration</source>
        <translation>无法打开校准</translation>
    </message>
    <message>
        <source>Save calibration</source>
        <translation>保存校准</translation>
    </message>
    <message>
        <source>Cannot save the calibration</source>
        <translation>无法保存校准</translation>
    </message>
    <message>
        <source>Preferences saved; a new language applies to windows opened from now on.</source>
        <translation>首选项已保存；新的语言将应用于此后打开的窗口。</translation>
    </message>
    <message>
        <source>World magnetic model unavailable: %1</source>
        <translation>世界地磁模型不可用：%1</translation>
    </message>
    <message>
        <source>&amp;History...</source>
        <translation>历史(&amp;H)...</translation>
    </message>
    <message>
        <source>&amp;Export calibration...</source>
        <translation>导出校准(&amp;E)...</translation>
    </message>
    <message>
        <source>Write the calibration for ArduPilot, PX4, a MotionCal board, C or MATLAB</source>
        <translation>将校准写成 ArduPilot、PX4、MotionCal 板、C 或 MATLAB 可用的格式</translation>
    </message>
    <message>
        <source>Calibration exported to %1</source>
        <translation>校准已导出到 %1</translation>
    </message>
    <message>
        <source>the wizard&apos;s fit</source>
        <translation>向导的拟合结果</translation>
    </message>
</context>
<context>
    <name>magcal::ui::PreferencesDialog</name>
    <message>
        <source>Preferences</source>
        <translation>首选项</translation>
    </message>
    <message>
        <source> deg</source>
        <translation> 度</translation>
    </message>
    <message>
        <source> m</source>
        <translation> m</translation>
    </message>
    <message>
        <source>Site latitude</source>
        <translation>站点纬度</translation>
    </message>
    <message>
        <source>Site longitude</source>
        <translation>站点经度</translation>
    </message>
    <message>
        <source>Site altitude</source>
        <translation>站点海拔</translation>
    </message>
    <message>
        <source>Language</source>
        <translation>语言</translation>
    </message>
    <message>
        <source>A SQLite file, or a PostgreSQL connection string (postgresql://user@host/db or host=... dbname=...) for a history several stations share. Empty: %1</source>
        <translation>SQLite 文件；多个工位共享历史时，填写 PostgreSQL 连接字符串（postgresql://user@host/db 或 host=... dbname=...）。留空：%1</translation>
    </message>
    <message>
        <source>History database</source>
        <translation>历史数据库</translation>
    </message>
    <message>
        <source>Station name</source>
        <translation>工位名称</translation>
    </message>
</context>
<context>
    <name>magcal::ui::TrainPage</name>
    <message>
        <source>epoch</source>
        <translation>轮次</translation>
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
        <source>training</source>
        <translation>训练集</translation>
    </message>
    <message>
        <source>method</source>
        <translation>方法</translation>
    </message>
    <message>
        <source>epoch %v of at most %m</source>
        <translation>第 %v 轮，最多 %m 轮</translation>
    </message>
    <message>
        <source>network %1 of %2: epoch %v of at most %m</source>
        <translation>第 %1/%2 个网络：第 %v 轮，最多 %m 轮</translation>
    </message>
    <message>
        <source>&lt;br&gt;&lt;b style=&apos;color:#b35900&apos;&gt;Warning:&lt;/b&gt; %1</source>
        <translation>&lt;br&gt;&lt;b style=&apos;color:#b35900&apos;&gt;警告：&lt;/b&gt;%1</translation>
    </message>
    <message>
        <source>Training in the background...</source>
        <translation>正在后台训练...</translation>
    </message>
    <message>
        <source>&lt;b style=&apos;color:#d62728&apos;&gt;Training stopped:&lt;/b&gt; %1. Press &quot;Train again&quot; to retry.</source>
        <translation>&lt;b style=&apos;color:#d62728&apos;&gt;训练已停止：&lt;/b&gt;%1。按“重新训练”重试。</translation>
    </message>
    <message>
        <source>Training loss (network MSE relative to the error its first stage leaves)</source>
        <translation>训练损失（网络均方误差相对第一级校正后剩余的误差）</translation>
    </message>
    <message>
        <source>relative MSE (1 = first stage alone)</source>
        <translation>相对均方误差（1 = 仅第一级）</translation>
    </message>
    <message>
        <source>A BP network learns the heading error the ellipsoid fit leaves; it is compared with the deviation table and with no correction on held-out time blocks (validation blocks choose, test blocks judge).</source>
        <translation>BP 神经网络学习椭球拟合后残留的航向误差；在留出的时间块上与偏差表及无校正进行比较（验证块用于选择，测试块用于评判）。</translation>
    </message>
    <message>
        <source>validation RMS (deg)</source>
        <translation>验证均方根 (度)</translation>
    </message>
    <message>
        <source>test RMS (deg)</source>
        <translation>测试均方根 (度)</translation>
    </message>
    <message>
        <source>test max |error| (deg)</source>
        <translation>测试最大 |误差| (度)</translation>
    </message>
    <message>
        <source>test per-sample RMS (deg)</source>
        <translation>测试逐样本均方根 (度)</translation>
    </message>
    <message>
        <source>early-stopping blocks</source>
        <translation>早停块</translation>
    </message>
    <message>
        <source>Trained %1 epochs (%2): relative MSE %3 on training, %4 on the early-stopping blocks. Samples: %6 in all, %7 train, %9 early stopping (both from the training blocks), %8 validation (choose), %5 test (judge). %10.</source>
        <translation>已训练 %1 轮（%2）：训练集相对均方误差 %3，早停块上为 %4。样本：共 %6 个，训练 %7 个，早停 %9 个（二者均取自训练块），验证 %8 个（用于选择），测试 %5 个（用于评判）。%10。</translation>
    </message>
</context>
<context>
    <name>magcal::ui::ValidatePage</name>
    <message>
        <source>Held-out heading error against reference heading</source>
        <translation>留出数据的航向误差随参考航向变化</translation>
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
        <translation>验证未通过仍写入（需要确认，并记入报告）</translation>
    </message>
    <message>
        <source>6. Validate</source>
        <translation>6. 验证</translation>
    </message>
    <message>
        <source>no correction</source>
        <translation>无校正</translation>
    </message>
    <message>
        <source> deg</source>
        <translation> 度</translation>
    </message>
    <message>
        <source>Limit, RMS of 1 s block means</source>
        <translation>限值：1 s 块均值的均方根</translation>
    </message>
    <message>
        <source>Limit, max |error| of block means</source>
        <translation>限值：块均值的最大 |误差|</translation>
    </message>
    <message>
        <source>Write a calibration that failed validation?</source>
        <translation>写入未通过验证的校准？</translation>
    </message>
    <message>
        <source>&lt;b style=&apos;color:#2ca02c&apos;&gt;PASS&lt;/b&gt;</source>
        <translation>&lt;b style=&apos;color:#2ca02c&apos;&gt;通过&lt;/b&gt;</translation>
    </message>
    <message>
        <source>&lt;b style=&apos;color:#d62728&apos;&gt;FAIL&lt;/b&gt;</source>
        <translation>&lt;b style=&apos;color:#d62728&apos;&gt;未通过&lt;/b&gt;</translation>
    </message>
    <message>
        <source>deviation table</source>
        <translation>偏差表</translation>
    </message>
    <message>
        <source>dev. table</source>
        <translation>偏差表</translation>
    </message>
    <message>
        <source>none</source>
        <translation>无</translation>
    </message>
    <message>
        <source>The correction is chosen on the validation blocks and judged on the separate test blocks. Nothing is written to the device before this page passes.</source>
        <translation>校正方法在验证块上选择，并在独立的测试块上评判。本页通过之前，不会向设备写入任何内容。</translation>
    </message>
    <message>
        <source>method</source>
        <translation>方法</translation>
    </message>
    <message>
        <source>validation RMS
(chooses)</source>
        <translation>验证均方根
（用于选择）</translation>
    </message>
    <message>
        <source>test RMS
(judges)</source>
        <translation>测试均方根
（用于评判）</translation>
    </message>
    <message>
        <source>test max
|error|</source>
        <translation>测试最大
|误差|</translation>
    </message>
    <message>
        <source>chosen</source>
        <translation>选用</translation>
    </message>
    <message>
        <source>heading
(deg)</source>
        <translation>航向
(度)</translation>
    </message>
    <message>
        <source>N
(blocks)</source>
        <translation>N
（块数）</translation>
    </message>
    <message>
        <source>mean</source>
        <translation>均值</translation>
    </message>
    <message>
        <source>RMS</source>
        <translation>均方根</translation>
    </message>
    <message>
        <source>max</source>
        <translation>最大</translation>
    </message>
    <message>
        <source>A correction must beat none by</source>
        <translation>校正须比无校正至少好</translation>
    </message>
    <message>
        <source>Held-out test blocks by 30 deg bin of reference heading: 1 s block means of the error (deg)</source>
        <translation>按参考航向 30 度区间划分的留出测试块：误差的 1 s 块均值（度）</translation>
    </message>
    <message>
        <source>The held-out heading error is outside the limits or worse than no correction. Write it to the device anyway? The report will say so.</source>
        <translation>留出数据的航向误差超出限值，或比无校正更差。仍要写入设备吗？报告中将注明此事。</translation>
    </message>
    <message>
        <source>no held-out data in this bin</source>
        <translation>此区间没有留出数据</translation>
    </message>
    <message>
        <source>yes</source>
        <translation>是</translation>
    </message>
    <message>
        <source> (chosen)</source>
        <translation>（选用）</translation>
    </message>
    <message>
        <source> chosen: &lt;b&gt;%1&lt;/b&gt;; on the test blocks RMS %2 deg, max %3 deg (limits %4 / %5 deg); no correction RMS %6 deg, max %7 deg.</source>
        <translation> 选用：&lt;b&gt;%1&lt;/b&gt;；测试块上均方根 %2 度，最大 %3 度（限值 %4 / %5 度）；无校正时均方根 %6 度，最大 %7 度。</translation>
    </message>
</context>
<context>
    <name>magcal::ui::VerifyPage</name>
    <message>
        <source>Read the device again</source>
        <translation>重新读取设备</translation>
    </message>
    <message>
        <source>Verify the device&apos;s calibration</source>
        <translation>验证设备中的校准</translation>
    </message>
    <message>
        <source>The calibration the device holds is read back and judged on the samples just recorded, against a fresh fit of them. Nothing is written to the device.</source>
        <translation>读回设备中保存的校准，在刚记录的样本上与这些样本的新拟合进行比较评判。不向设备写入任何内容。</translation>
    </message>
    <message>
        <source>stored on the device</source>
        <translation>设备中保存的</translation>
    </message>
    <message>
        <source>fresh fit of these samples</source>
        <translation>这些样本的新拟合</translation>
    </message>
    <message>
        <source>hard iron b (uT)</source>
        <translation>硬铁 b (uT)</translation>
    </message>
    <message>
        <source>|B| R (uT)</source>
        <translation>|B| R (uT)</translation>
    </message>
    <message>
        <source>residual on these samples, RMS</source>
        <translation>在这些样本上的残差，RMS</translation>
    </message>
    <message>
        <source>heading difference, level, RMS</source>
        <translation>航向差，水平，RMS</translation>
    </message>
    <message>
        <source>predicted heading error (1 sigma)</source>
        <translation>预测航向误差（1 sigma）</translation>
    </message>
    <message>
        <source>samples</source>
        <translation>样本</translation>
    </message>
    <message>
        <source>&lt;b style=&apos;color:#d62728&apos;&gt;The AHRS is not connected.&lt;/b&gt; Reconnect it and read again.</source>
        <translation>&lt;b style=&apos;color:#d62728&apos;&gt;AHRS 未连接。&lt;/b&gt;请重新连接后再读取。</translation>
    </message>
    <message>
        <source>Reading the device&apos;s calibration and fitting %1 samples...</source>
        <translation>正在读取设备中的校准并拟合 %1 个样本……</translation>
    </message>
    <message>
        <source>&lt;b style=&apos;color:#d62728&apos;&gt;The check failed:&lt;/b&gt; %1</source>
        <translation>&lt;b style=&apos;color:#d62728&apos;&gt;检验失败：&lt;/b&gt;%1</translation>
    </message>
    <message>
        <source>&lt;b style=&apos;color:#d62728&apos;&gt;The device&apos;s calibration could not be read:&lt;/b&gt; %1</source>
        <translation>&lt;b style=&apos;color:#d62728&apos;&gt;无法读取设备中的校准：&lt;/b&gt;%1</translation>
    </message>
    <message>
        <source>none (factory state)</source>
        <translation>无（出厂状态）</translation>
    </message>
    <message>
        <source>(the comparison)</source>
        <translation>（比较基准）</translation>
    </message>
    <message>
        <source>&lt;b style=&apos;color:#2ca02c&apos;&gt;KEEP&lt;/b&gt; the calibration the device holds.</source>
        <translation>&lt;b style=&apos;color:#2ca02c&apos;&gt;保留&lt;/b&gt;设备中保存的校准。</translation>
    </message>
    <message>
        <source>&lt;b style=&apos;color:#d62728&apos;&gt;RECALIBRATE&lt;/b&gt;: the calibration the device holds no longer fits this unit.</source>
        <translation>&lt;b style=&apos;color:#d62728&apos;&gt;重新校准&lt;/b&gt;：设备中保存的校准已不再适合本设备。</translation>
    </message>
    <message>
        <source>&lt;b style=&apos;color:#b07000&apos;&gt;CANNOT TELL&lt;/b&gt;: these samples do not determine a calibration.</source>
        <translation>&lt;b style=&apos;color:#b07000&apos;&gt;无法判断&lt;/b&gt;：这些样本不足以确定校准。</translation>
    </message>
    <message>
        <source>&lt;br&gt;&lt;small&gt;Nothing was written to the device.&lt;/small&gt;</source>
        <translation>&lt;br&gt;&lt;small&gt;未向设备写入任何内容。&lt;/small&gt;</translation>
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
        <translation>先暂存校准、读回并比较，然后再提交。任何一步失败，设备都保留原有校准；原有校准也会事先保存到文件。</translation>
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
        <translation>硬铁 x (uT)</translation>
    </message>
    <message>
        <source>hard iron y (uT)</source>
        <translation>硬铁 y (uT)</translation>
    </message>
    <message>
        <source>hard iron z (uT)</source>
        <translation>硬铁 z (uT)</translation>
    </message>
    <message>
        <source>soft iron W%1%2</source>
        <translation>软铁 W%1%2</translation>
    </message>
    <message>
        <source>|B| R (uT)</source>
        <translation>|B| R (uT)</translation>
    </message>
    <message>
        <source>Ready to write the %1 calibration%2.</source>
        <translation>准备写入 %1 校准%2。</translation>
    </message>
    <message>
        <source> and the heading network</source>
        <translation>以及航向网络</translation>
    </message>
    <message>
        <source>&lt;b style=&apos;color:#d62728&apos;&gt;Validation has not passed: nothing can be written.&lt;/b&gt;</source>
        <translation>&lt;b style=&apos;color:#d62728&apos;&gt;验证未通过：不能写入任何内容。&lt;/b&gt;</translation>
    </message>
    <message>
        <source>&lt;b style=&apos;color:#d62728&apos;&gt;The AHRS is not connected.&lt;/b&gt; Reconnect it and write again.</source>
        <translation>&lt;b style=&apos;color:#d62728&apos;&gt;AHRS 未连接。&lt;/b&gt;请重新连接后再写入。</translation>
    </message>
    <message>
        <source>Writing...</source>
        <translation>正在写入...</translation>
    </message>
    <message>
        <source>previous calibration could not be read: %1
</source>
        <translation>无法读取原有校准：%1
</translation>
    </message>
    <message>
        <source>previous calibration saved to %1
</source>
        <translation>原有校准已保存到 %1
</translation>
    </message>
    <message>
        <source>n/a</source>
        <translation>不适用</translation>
    </message>
    <message>
        <source>&lt;b style=&apos;color:#2ca02c&apos;&gt;Written and verified.&lt;/b&gt; Active generation %1; the read-back matches what was sent.</source>
        <translation>&lt;b style=&apos;color:#2ca02c&apos;&gt;已写入并验证。&lt;/b&gt;当前生效版本 %1；读回值与发送值一致。</translation>
    </message>
    <message>
        <source>&lt;b style=&apos;color:#d62728&apos;&gt;Write failed (%1):&lt;/b&gt; %2. The device keeps its previous calibration.</source>
        <translation>&lt;b style=&apos;color:#d62728&apos;&gt;写入失败（%1）：&lt;/b&gt;%2。设备保留原有校准。</translation>
    </message>
    <message>
        <source>; the chosen deviation table has no place on the device and goes into the calibration file</source>
        <translation>；所选偏差表无法存入设备，将写入校准文件</translation>
    </message>
    <message>
        <source>; validation chose no heading correction</source>
        <translation>；验证选择了不做航向校正</translation>
    </message>
    <message>
        <source> (magnetometer only: no heading correction without a reference)</source>
        <translation>（仅磁力计：没有参考就没有航向修正）</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>Magnetometer calibration workstation</source>
        <translation>磁力计校准工作站</translation>
    </message>
    <message>
        <source>Open on the simulated AHRS and reference IMU.</source>
        <translation>使用模拟的 AHRS 和参考 IMU 打开。</translation>
    </message>
    <message>
        <source>User interface language.</source>
        <translation>用户界面语言。</translation>
    </message>
</context>
<context>
    <name>magcal::report::ReportText</name>
    <message>
        <source>not recorded</source>
        <translation>未记录</translation>
    </message>
    <message>
        <source>PASS</source>
        <translation>合格</translation>
    </message>
    <message>
        <source>FAIL</source>
        <translation>不合格</translation>
    </message>
    <message>
        <source>none (calibrated magnetometer)</source>
        <translation>无（仅磁力计校准）</translation>
    </message>
    <message>
        <source>deviation table</source>
        <translation>偏差表</translation>
    </message>
    <message>
        <source>Fourier series</source>
        <translation>傅里叶级数</translation>
    </message>
    <message>
        <source>neural network</source>
        <translation>神经网络</translation>
    </message>
    <message>
        <source>Magnetometer calibration certificate</source>
        <translation>磁力计校准证书</translation>
    </message>
    <message>
        <source>Device</source>
        <translation>设备</translation>
    </message>
    <message>
        <source>Calibration</source>
        <translation>校准</translation>
    </message>
    <message>
        <source>Model</source>
        <translation>型号</translation>
    </message>
    <message>
        <source>Station</source>
        <translation>工作站</translation>
    </message>
    <message>
        <source>Serial number</source>
        <translation>序列号</translation>
    </message>
    <message>
        <source>Operator</source>
        <translation>操作员</translation>
    </message>
    <message>
        <source>Firmware</source>
        <translation>固件</translation>
    </message>
    <message>
        <source>Site</source>
        <translation>地点</translation>
    </message>
    <message>
        <source>Protocol</source>
        <translation>协议</translation>
    </message>
    <message>
        <source>Date (UTC)</source>
        <translation>日期（UTC）</translation>
    </message>
    <message>
        <source>Port</source>
        <translation>端口</translation>
    </message>
    <message>
        <source>Calibrated with</source>
        <translation>校准软件</translation>
    </message>
    <message>
        <source>Input file</source>
        <translation>输入文件</translation>
    </message>
    <message>
        <source>Report made by</source>
        <translation>报告生成</translation>
    </message>
    <message>
        <source>Input SHA-256</source>
        <translation>输入 SHA-256</translation>
    </message>
    <message>
        <source>Report source</source>
        <translation>报告来源</translation>
    </message>
    <message>
        <source>calibration wizard</source>
        <translation>校准向导</translation>
    </message>
    <message>
        <source>Verdict</source>
        <translation>结论</translation>
    </message>
    <message>
        <source>Overall: %1</source>
        <translation>总体结论：%1</translation>
    </message>
    <message>
        <source>No calibration was fitted.</source>
        <translation>未拟合任何校准。</translation>
    </message>
    <message>
        <source>Check</source>
        <translation>检查项</translation>
    </message>
    <message>
        <source>Limit</source>
        <translation>限值</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>数值</translation>
    </message>
    <message>
        <source>Result</source>
        <translation>结果</translation>
    </message>
    <message>
        <source>Residual RMS</source>
        <translation>残差均方根</translation>
    </message>
    <message>
        <source>&lt; %1 % of R</source>
        <translation>&lt; R 的 %1 %</translation>
    </message>
    <message>
        <source>Sphere coverage</source>
        <translation>球面覆盖率</translation>
    </message>
    <message>
        <source>≥ %1 % of 100 regions</source>
        <translation>≥ 100 个区域的 %1 %</translation>
    </message>
    <message>
        <source>Coverage gaps (MotionCal)</source>
        <translation>覆盖空缺（MotionCal）</translation>
    </message>
    <message>
        <source>&lt; %1 % (warning)</source>
        <translation>&lt; %1 %（警告）</translation>
    </message>
    <message>
        <source>WARNING</source>
        <translation>警告</translation>
    </message>
    <message>
        <source>Hard-iron 1σ</source>
        <translation>硬铁 1σ</translation>
    </message>
    <message>
        <source>≤ %1 % of R</source>
        <translation>≤ R 的 %1 %</translation>
    </message>
    <message>
        <source>Predicted heading error (1σ)</source>
        <translation>预测航向误差（1σ）</translation>
    </message>
    <message>
        <source>≤ %1°</source>
        <translation>≤ %1°</translation>
    </message>
    <message>
        <source>|B| against the WMM</source>
        <translation>|B| 与 WMM 比较</translation>
    </message>
    <message>
        <source>within %1 % of %2 µT</source>
        <translation>在 %2 µT 的 %1 % 以内</translation>
    </message>
    <message>
        <source>Fit verdict</source>
        <translation>拟合结论</translation>
    </message>
    <message>
        <source>all of the above</source>
        <translation>以上全部</translation>
    </message>
    <message>
        <source> (overridden by the operator)</source>
        <translation>（操作员已强制通过）</translation>
    </message>
    <message>
        <source>Heading validation (held-out blocks)</source>
        <translation>航向验证（留出数据块）</translation>
    </message>
    <message>
        <source>RMS ≤ %1°, max ≤ %2°</source>
        <translation>均方根 ≤ %1°，最大值 ≤ %2°</translation>
    </message>
    <message>
        <source>Write-back</source>
        <translation>写回</translation>
    </message>
    <message>
        <source>read back equal</source>
        <translation>回读一致</translation>
    </message>
    <message>
        <source>Reason: %1</source>
        <translation>原因：%1</translation>
    </message>
    <message>
        <source>Warning: %1</source>
        <translation>警告：%1</translation>
    </message>
    <message>
        <source>Before and after</source>
        <translation>校准前后对比</translation>
    </message>
    <message>
        <source>A calibration file does not store the samples it was fitted on, so no before/after charts are drawn. Make the report from the session file (or the wizard) to see them; the input is identified by its SHA-256 above.</source>
        <translation>校准文件不保存拟合所用的样本，因此不绘制校准前后对比图。请用会话文件（或校准向导）生成报告以查看这些图；输入数据由上方的 SHA-256 标识。</translation>
    </message>
    <message>
        <source>This input stores no accepted samples, so no before/after charts are drawn.</source>
        <translation>此输入未保存已接受的样本，因此不绘制校准前后对比图。</translation>
    </message>
    <message>
        <source>raw</source>
        <translation>原始</translation>
    </message>
    <message>
        <source>calibrated</source>
        <translation>校准后</translation>
    </message>
    <message>
        <source>|B| of the %1 accepted samples, as deviation from its median: raw (input unit %2) and calibrated (%3).</source>
        <translation>%1 个已接受样本的 |B| 相对其中位数的偏差：原始（输入单位 %2）与校准后（%3）。</translation>
    </message>
    <message>
        <source>deviation of |B| from its median (%)</source>
        <translation>|B| 相对中位数的偏差（%）</translation>
    </message>
    <message>
        <source>samples</source>
        <translation>样本数</translation>
    </message>
    <message>
        <source>%1%2 projection</source>
        <translation>%1%2 投影</translation>
    </message>
    <message>
        <source>Dashed circle: the fitted field strength R = %1 %2. Raw samples lie on an offset, tilted ellipsoid; calibrated samples should lie on the circle in every projection.</source>
        <translation>虚线圆：拟合的磁场强度 R = %1 %2。原始样本位于偏移且倾斜的椭球上；校准后的样本在每个投影中都应落在圆上。</translation>
    </message>
    <message>
        <source>Heading against the reference</source>
        <translation>航向与参考对比</translation>
    </message>
    <message>
        <source>No heading comparison: %1.</source>
        <translation>无航向对比：%1。</translation>
    </message>
    <message>
        <source>no reference was used</source>
        <translation>未使用参考设备</translation>
    </message>
    <message>
        <source>reference heading (°)</source>
        <translation>参考航向（°）</translation>
    </message>
    <message>
        <source>heading error (°)</source>
        <translation>航向误差（°）</translation>
    </message>
    <message>
        <source>Mean heading error of the held-out 1 s blocks in 30° bins of reference heading, per correction (%1 samples).</source>
        <translation>按参考航向 30° 分区的留出 1 s 数据块平均航向误差，按校正方法分列（%1 个样本）。</translation>
    </message>
    <message>
        <source>Correction</source>
        <translation>校正方法</translation>
    </message>
    <message>
        <source>Blocks</source>
        <translation>数据块</translation>
    </message>
    <message>
        <source>RMS (°)</source>
        <translation>均方根（°）</translation>
    </message>
    <message>
        <source>Max |error| (°)</source>
        <translation>最大 |误差|（°）</translation>
    </message>
    <message>
        <source>95 % (°)</source>
        <translation>95 %（°）</translation>
    </message>
    <message>
        <source>Mean (°)</source>
        <translation>平均值（°）</translation>
    </message>
    <message>
        <source>Reference (°)</source>
        <translation>参考（°）</translation>
    </message>
    <message>
        <source>no data</source>
        <translation>无数据</translation>
    </message>
    <message>
        <source>Table 1: corrected heading (°) at each reference heading (held-out blocks within ±15°).</source>
        <translation>表 1：各参考航向下的校正后航向（°）（±15° 以内的留出数据块）。</translation>
    </message>
    <message>
        <source>Parameters (1σ)</source>
        <translation>参数（1σ）</translation>
    </message>
    <message>
        <source>Correction: calibrated = W · (raw − b); raw in %1, calibrated in %2.</source>
        <translation>校正公式：校准值 = W · (原始值 − b)；原始值单位 %1，校准值单位 %2。</translation>
    </message>
    <message>
        <source>Parameter</source>
        <translation>参数</translation>
    </message>
    <message>
        <source>Hard iron b (%1)</source>
        <translation>硬铁 b（%1）</translation>
    </message>
    <message>
        <source>Soft iron W, row %1</source>
        <translation>软铁 W，第 %1 行</translation>
    </message>
    <message>
        <source>Figure</source>
        <translation>指标</translation>
    </message>
    <message>
        <source>Field strength R (%1)</source>
        <translation>磁场强度 R（%1）</translation>
    </message>
    <message>
        <source>Residual RMS (%1)</source>
        <translation>残差均方根（%1）</translation>
    </message>
    <message>
        <source>std |B| before (%1) / after (%2)</source>
        <translation>|B| 标准差 校准前（%1）/ 校准后（%2）</translation>
    </message>
    <message>
        <source>Samples</source>
        <translation>样本数</translation>
    </message>
    <message>
        <source>Coverage (MotionCal gaps / variance / wobble / fit error)</source>
        <translation>覆盖（MotionCal 空缺 / 方差 / 摆动 / 拟合误差）</translation>
    </message>
    <message>
        <source>Solver</source>
        <translation>求解器</translation>
    </message>
    <message>
        <source>%1 iterations, %2; %3 samples down-weighted</source>
        <translation>%1 次迭代，%2；%3 个样本被降权</translation>
    </message>
    <message>
        <source>Physical parameters (error model)</source>
        <translation>物理参数（误差模型）</translation>
    </message>
    <message>
        <source>The sensor error model G' = C_a C_d C_k C_b G0 + O + B_H: the ellipsoid gives the instrument's scale factors C_k and non-orthogonality C_d (from the upper-triangular correction U = Q W), and the total offset O' = O + B_H (zero bias and hard iron cannot be told apart without a second field).</source>
        <translation>传感器误差模型 G' = C_a C_d C_k C_b G0 + O + B_H：椭球给出仪器的比例因子 C_k 和非正交性 C_d（来自上三角校正 U = Q W），以及总偏移 O' = O + B_H（没有第二个磁场时，零偏与硬铁无法区分）。</translation>
    </message>
    <message>
        <source>Value ± 1σ</source>
        <translation>数值 ± 1σ</translation>
    </message>
    <message>
        <source>Scale factors kx, ky, kz</source>
        <translation>比例因子 kx, ky, kz</translation>
    </message>
    <message>
        <source>Non-orthogonality α, β, γ (°)</source>
        <translation>非正交角 α, β, γ（°）</translation>
    </message>
    <message>
        <source>Total offset O' = O + B_H (%1)</source>
        <translation>总偏移 O' = O + B_H（%1）</translation>
    </message>
    <message>
        <source>Misalignment to the accelerometer (rotation vector, °)</source>
        <translation>相对加速度计的安装偏差（旋转向量，°）</translation>
    </message>
    <message>
        <source>Misalignment C_a</source>
        <translation>安装偏差 C_a</translation>
    </message>
    <message>
        <source>not observable from the ellipsoid alone (needs the accelerometer's dip fit or a reference); rotation between U and W: %1°</source>
        <translation>仅凭椭球无法观测（需要加速度计倾角拟合或参考设备）；U 与 W 之间的旋转：%1°</translation>
    </message>
    <message>
        <source>Method choice</source>
        <translation>方法选择</translation>
    </message>
    <message>
        <source> (robust M-estimator)</source>
        <translation>（稳健 M 估计）</translation>
    </message>
    <message>
        <source>Magnetometer model: %1%2, as requested.</source>
        <translation>磁力计模型：%1%2（按指定）。</translation>
    </message>
    <message>
        <source>Magnetometer model: %1%2, chosen by 5-fold cross-validation of the held-out residual.</source>
        <translation>磁力计模型：%1%2，由留出残差的 5 折交叉验证选定。</translation>
    </message>
    <message>
        <source>Held-out RMS (%1)</source>
        <translation>留出均方根（%1）</translation>
    </message>
    <message>
        <source>Training RMS</source>
        <translation>训练均方根</translation>
    </message>
    <message>
        <source>Chosen</source>
        <translation>选定</translation>
    </message>
    <message>
        <source>Note</source>
        <translation>备注</translation>
    </message>
    <message>
        <source>yes</source>
        <translation>是</translation>
    </message>
    <message>
        <source>Heading correction: %1, chosen on the validation blocks.</source>
        <translation>航向校正：%1，在验证数据块上选定。</translation>
    </message>
    <message>
        <source>Failed: %1</source>
        <translation>未通过：%1</translation>
    </message>
    <message>
        <source>Write-back to the device</source>
        <translation>写回设备</translation>
    </message>
    <message>
        <source>This input does not record a write-back (see the device's own log or the calibration history).</source>
        <translation>此输入未记录写回（请查看设备日志或校准历史）。</translation>
    </message>
    <message>
        <source>Nothing was written to the device.</source>
        <translation>未向设备写入任何内容。</translation>
    </message>
    <message>
        <source>Written and verified by reading back.</source>
        <translation>已写入并经回读验证。</translation>
    </message>
    <message>
        <source>Write-back failed: %1</source>
        <translation>写回失败：%1</translation>
    </message>
    <message>
        <source>Step</source>
        <translation>步骤</translation>
    </message>
    <message>
        <source>What was done</source>
        <translation>执行内容</translation>
    </message>
    <message>
        <source>Previous calibration saved to %1.</source>
        <translation>先前的校准已保存到 %1。</translation>
    </message>
    <message>
        <source>MagCal calibration certificate · %1 · %2</source>
        <translation>MagCal 磁力计校准证书 · %1 · %2</translation>
    </message>
    <message>
        <source>the session file stores the heading recording but not the held-out comparison the wizard computed; the wizard's own report shows it</source>
        <translation>会话文件保存了航向记录，但未保存向导计算的留出对比；向导生成的报告中有此内容</translation>
    </message>
    <message>
        <source>no reference IMU was connected, so no heading comparison was made</source>
        <translation>未连接参考 IMU，因此未进行航向对比</translation>
    </message>
    <message>
        <source>a calibration file holds the magnetometer fit only; heading is compared on a session with a reference IMU (wizard) or by magcal evaluate</source>
        <translation>校准文件只包含磁力计拟合；航向对比需在连接参考 IMU 的会话（向导）中或用 magcal evaluate 进行</translation>
    </message>
    <message>
        <source>no reference heading was recorded</source>
        <translation>未记录参考航向</translation>
    </message>
    <message>
        <source>Heading-correction network training</source>
        <translation>航向校正网络训练</translation>
    </message>
    <message>
        <source>No network was trained: %1.</source>
        <translation>未训练网络：%1。</translation>
    </message>
    <message>
        <source>no training was recorded</source>
        <translation>未记录训练过程</translation>
    </message>
    <message>
        <source>training</source>
        <translation>训练样本</translation>
    </message>
    <message>
        <source>early-stopping blocks</source>
        <translation>早停数据块</translation>
    </message>
    <message>
        <source>epoch</source>
        <translation>训练轮次</translation>
    </message>
    <message>
        <source>relative MSE</source>
        <translation>相对均方误差</translation>
    </message>
    <message>
        <source>Loss of the heading-correction network after each of its %1 epochs: mean squared heading error relative to the one its first stage (the field refinement) leaves (1 = no better than the first stage alone), on the training samples and on the early-stopping blocks that ended the training.</source>
        <translation>航向校正网络在其 %1 个训练轮次中每轮之后的损失：相对于其第一级（磁场细化）校正后剩余航向误差的均方误差（1 表示不比仅用第一级更好），分别在训练样本和结束训练的早停数据块上计算。</translation>
    </message>
    <message>
        <source>without a reference IMU there is no true heading to train a network on</source>
        <translation>没有参考 IMU，就没有可用于训练网络的真实航向</translation>
    </message>
    <message>
        <source>verify only checks the stored calibration and trains nothing</source>
        <translation>仅验证模式只检查设备中存储的校准，不训练任何模型</translation>
    </message>
    <message>
        <source>the training reported no epochs</source>
        <translation>训练未报告任何轮次</translation>
    </message>
    <message>
        <source>the wizard did not reach the training step</source>
        <translation>向导未进行到训练步骤</translation>
    </message>
    <message>
        <source>the session records no training curve (saved before training, or by an older workstation)</source>
        <translation>会话未记录训练曲线（在训练前保存，或由旧版工作站保存）</translation>
    </message>
    <message>
        <source>a calibration file holds the trained model but not its training curve; the wizard&apos;s report and the session&apos;s show it</source>
        <translation>校准文件保存训练好的模型，但不保存其训练曲线；向导报告和会话报告中有此曲线</translation>
    </message>
    <message>
        <source>the calibration holds no heading-correction network</source>
        <translation>该校准不含航向校正网络</translation>
    </message>
    <message>
        <source>KEEP the calibration the device holds</source>
        <translation>保留设备中的校准</translation>
    </message>
    <message>
        <source>RECALIBRATE the device</source>
        <translation>需要重新校准设备</translation>
    </message>
    <message>
        <source>CANNOT TELL from these samples</source>
        <translation>无法根据这些样本判断</translation>
    </message>
    <message>
        <source>NONE: the device&apos;s calibration could not be read</source>
        <translation>无：无法读取设备中的校准</translation>
    </message>
</context>
<context>
    <name>magcal::report::CoreMessages</name>
    <message>
        <source>radius out of range: field strength %1 %2 outside %3..%4 %5</source>
        <translation>半径超出范围：场强 %1 %2 不在 %3..%4 %5 之内</translation>
    </message>
    <message>
        <source>offsets too large: |hard iron| %1 %2 above %3 %4</source>
        <translation>偏移过大：|硬铁| %1 %2 超过 %3 %4</translation>
    </message>
    <message>
        <source>offsets too large: |hard iron| is %1 times the field radius</source>
        <translation>偏移过大：|硬铁| 为场半径的 %1 倍</translation>
    </message>
    <message>
        <source>radius out of range: %1 %2 differs from the expected %3 %4 (world magnetic model) by more than 20 %</source>
        <translation>半径超出范围：%1 %2 与预期值 %3 %4（世界磁场模型）相差超过 20 %</translation>
    </message>
    <message>
        <source>scaling implausible: soft-iron eigenvalues %1..%2 outside 0.2..5</source>
        <translation>缩放不合理：软铁特征值 %1..%2 超出 0.2..5</translation>
    </message>
    <message>
        <source>strong soft iron or scale mismatch: axis ratio %1</source>
        <translation>软铁较强或各轴比例失配：轴比 %1</translation>
    </message>
    <message>
        <source>residual too high: %1 % of the radius (limit 5 %)</source>
        <translation>残差过高：为半径的 %1 %（上限 5 %）</translation>
    </message>
    <message>
        <source>residual high: %1 % of the radius</source>
        <translation>残差偏高：为半径的 %1 %</translation>
    </message>
    <message>
        <source>coverage too low: %1 % of the 100 sphere regions hit (at least 20 % needed)</source>
        <translation>覆盖率过低：100 个球面区域中仅覆盖 %1 %（至少需要 20 %）</translation>
    </message>
    <message>
        <source>coverage: gaps %1 % (MotionCal needs &lt; 15 %); turn the unit through more orientations</source>
        <translation>覆盖：空缺 %1 %（MotionCal 要求 &lt; 15 %）；请将设备转过更多姿态</translation>
    </message>
    <message>
        <source>hard iron not observable from these samples: 1-sigma up to %1 %2 (&gt; 5 % of the radius)</source>
        <translation>这些样本无法确定硬铁：1σ 最大 %1 %2（&gt; 半径的 5 %）</translation>
    </message>
    <message>
        <source>planar data: the vertical offset and the xz/yz soft-iron terms are not observable; the fit leans on priors (give the location for the WMM field strength)</source>
        <translation>平面数据：垂直偏移和 xz/yz 软铁项不可观测；拟合依赖先验（请提供位置以获得 WMM 场强）</translation>
    </message>
    <message>
        <source>narrow tilt: sample directions cover only a cap of the sphere; the full ellipsoid is ill-conditioned and held by priors</source>
        <translation>倾斜范围窄：样本方向只覆盖球面的一小块；完整椭球病态，由先验约束</translation>
    </message>
    <message>
        <source>heading not determined by these samples: predicted heading error %1 deg (1 sigma, limit %2 deg); turn the unit through more orientations</source>
        <translation>这些样本无法确定航向：预测航向误差 %1°（1σ，上限 %2°）；请将设备转过更多姿态</translation>
    </message>
    <message>
        <source>predicted heading error %1 deg (1 sigma) from the fit covariance</source>
        <translation>由拟合协方差预测的航向误差为 %1°（1σ）</translation>
    </message>
    <message>
        <source>dip angle varies by %1 deg (1 sigma) against the accelerometer: disturbance or motion</source>
        <translation>相对加速度计的磁倾角变化 %1°（1σ）：存在干扰或运动</translation>
    </message>
    <message>
        <source>mean dip %1 deg differs from the expected %2 deg</source>
        <translation>平均磁倾角 %1° 与预期的 %2° 不符</translation>
    </message>
    <message>
        <source>converged (relative cost change below 1e-8)</source>
        <translation>已收敛（代价相对变化小于 1e-8）</translation>
    </message>
    <message>
        <source>converged (no further decrease)</source>
        <translation>已收敛（代价不再下降）</translation>
    </message>
    <message>
        <source>iteration limit</source>
        <translation>达到迭代上限</translation>
    </message>
    <message>
        <source>current calibration kept</source>
        <translation>保留当前校准</translation>
    </message>
    <message>
        <source>the training blocks cover %1 of %2 heading sectors of 30 deg (too few samples in %3 deg): the correction is extrapolated there; record turns through every heading</source>
        <translation>训练数据块覆盖了 %2 个 30° 航向扇区中的 %1 个（%3° 样本过少）：这些航向上的校正是外推的；请转过每一个航向进行记录</translation>
    </message>
    <message>
        <source>the training blocks hold %1 s of data with a reference (less than %2 s): a correction learned from so little may not carry over to other recordings; record minutes of the unit moved as it will be used</source>
        <translation>训练数据块只含 %1 s 带参考的数据（少于 %2 s）：由这么少的数据学到的校正可能无法推广到其他记录；请按实际使用方式移动设备并记录数分钟</translation>
    </message>
    <message>
        <source>chosen: expected heading error %1 deg (sigma %2, bias %3 against %4); reference: lowest held-out residual</source>
        <translation>选定：预期航向误差 %1°（σ %2，相对 %4 的偏差 %3）；基准：留出残差最低</translation>
    </message>
    <message>
        <source>chosen: expected heading error %1 deg (sigma %2, bias %3 against %4)</source>
        <translation>选定：预期航向误差 %1°（σ %2，相对 %4 的偏差 %3）</translation>
    </message>
    <message>
        <source>refused: expected heading error %1 deg (sigma %2, bias %3 against %4); reference: lowest held-out residual</source>
        <translation>未选：预期航向误差 %1°（σ %2，相对 %4 的偏差 %3）；基准：留出残差最低</translation>
    </message>
    <message>
        <source>refused: expected heading error %1 deg (sigma %2, bias %3 against %4)</source>
        <translation>未选：预期航向误差 %1°（σ %2，相对 %4 的偏差 %3）</translation>
    </message>
    <message>
        <source>; gyroscope heading %1 deg</source>
        <translation>；陀螺仪航向残差 %1°</translation>
    </message>
    <message>
        <source>; gyroscope heading %1 deg: overruled by the gyroscope</source>
        <translation>；陀螺仪航向残差 %1°：被陀螺仪否决</translation>
    </message>
    <message>
        <source>; gyroscope heading %1 deg (%2 sigma more consistent than %3)</source>
        <translation>；陀螺仪航向残差 %1°（与陀螺仪的一致性比 %3 高 %2σ）</translation>
    </message>
    <message>
        <source>; gyroscope heading %1 deg (%2 sigma less consistent than %3)</source>
        <translation>；陀螺仪航向残差 %1°（与陀螺仪的一致性比 %3 低 %2σ）</translation>
    </message>
    <message>
        <source>; gyroscope heading %1 deg (%2 sigma more consistent than %3): the gyroscope&apos;s choice</source>
        <translation>；陀螺仪航向残差 %1°（与陀螺仪的一致性比 %3 高 %2σ）：由陀螺仪选定</translation>
    </message>
</context>
<context>
    <name>magcal::ui::ExportDialog</name>
    <message>
        <source>ArduPilot parameters</source>
        <translation>ArduPilot 参数</translation>
    </message>
    <message>
        <source>ArduPilot parameter files (*.param)</source>
        <translation>ArduPilot 参数文件 (*.param)</translation>
    </message>
    <message>
        <source>COMPASS_OFS, DIA, ODI and SCALE as NAME,VALUE lines (Mission Planner, MAVProxy), in milligauss: corrected = M (SCALE (raw + OFS)).</source>
        <translation>COMPASS_OFS、DIA、ODI 和 SCALE，每行 NAME,VALUE（Mission Planner、MAVProxy），单位毫高斯：校正值 = M (SCALE (原始值 + OFS))。</translation>
    </message>
    <message>
        <source>PX4 parameters</source>
        <translation>PX4 参数</translation>
    </message>
    <message>
        <source>PX4 parameter files (*.params)</source>
        <translation>PX4 参数文件 (*.params)</translation>
    </message>
    <message>
        <source>CAL_MAGn offsets, scales and off-diagonals in gauss, in QGroundControl&apos;s parameter file: corrected = S (raw - OFF).</source>
        <translation>CAL_MAGn 的偏移、比例和非对角项，单位高斯，QGroundControl 参数文件格式：校正值 = S (原始值 - OFF)。</translation>
    </message>
    <message>
        <source>MotionCal EEPROM image</source>
        <translation>MotionCal EEPROM 映像</translation>
    </message>
    <message>
        <source>EEPROM images (*.bin)</source>
        <translation>EEPROM 映像 (*.bin)</translation>
    </message>
    <message>
        <source>The 68-byte image MotionCal sends and Adafruit_Sensor_Calibration stores (hard iron, soft iron, field strength, CRC-16).</source>
        <translation>MotionCal 发送、Adafruit_Sensor_Calibration 存储的 68 字节映像（硬铁、软铁、场强、CRC-16）。</translation>
    </message>
    <message>
        <source>C header</source>
        <translation>C 头文件</translation>
    </message>
    <message>
        <source>C headers (*.h)</source>
        <translation>C 头文件 (*.h)</translation>
    </message>
    <message>
        <source>static const float arrays and an inline function applying W (raw - b).</source>
        <translation>static const float 数组和一个计算 W (raw - b) 的内联函数。</translation>
    </message>
    <message>
        <source>MATLAB (A, b, expmfs)</source>
        <translation>MATLAB (A, b, expmfs)</translation>
    </message>
    <message>
        <source>MATLAB scripts (*.m)</source>
        <translation>MATLAB 脚本 (*.m)</translation>
    </message>
    <message>
        <source>A, b and expmfs in the convention of MATLAB&apos;s magcal: C = (D - b) A, A = W&apos;.</source>
        <translation>按 MATLAB magcal 约定的 A、b 和 expmfs：C = (D - b) A，A = W&apos;。</translation>
    </message>
    <message>
        <source>Leave out the rotation part of W if it has one</source>
        <translation>若 W 含旋转部分，则将其舍去</translation>
    </message>
    <message>
        <source>ArduPilot, PX4 and the EEPROM hold only a symmetric matrix. Without this a non-symmetric W is refused; with it the symmetric part S of W = R S is exported and the angle of R is reported.</source>
        <translation>ArduPilot、PX4 和 EEPROM 只能保存对称矩阵。不勾选时拒绝非对称的 W；勾选后导出 W = R S 的对称部分 S，并报告 R 的角度。</translation>
    </message>
    <message>
        <source>Browse...</source>
        <translation>浏览...</translation>
    </message>
    <message>
        <source>Export calibration</source>
        <translation>导出校准</translation>
    </message>
    <message>
        <source>Format</source>
        <translation>格式</translation>
    </message>
    <message>
        <source>Magnetometer instance</source>
        <translation>磁力计编号</translation>
    </message>
    <message>
        <source>File</source>
        <translation>文件</translation>
    </message>
    <message>
        <source>Export</source>
        <translation>导出</translation>
    </message>
    <message>
        <source>Calibration: %1</source>
        <translation>校准：%1</translation>
    </message>
    <message>
        <source>Export calibration as %1</source>
        <translation>将校准导出为 %1</translation>
    </message>
    <message>
        <source>Choose the file to write (type its name or press Browse...).</source>
        <translation>请选择要写入的文件（输入文件名或点击“浏览...”）。</translation>
    </message>
    <message>
        <source>Cannot export the calibration</source>
        <translation>无法导出校准</translation>
    </message>
    <message>
        <source>The calibration cannot be written as %1; %2 was not written.

%3</source>
        <translation>该校准无法写成 %1；未写入 %2。

%3</translation>
    </message>
    <message>
        <source>Export failed</source>
        <translation>导出失败</translation>
    </message>
    <message>
        <source>Cannot write %1:
%2

Nothing was written; a file already there is unchanged.</source>
        <translation>无法写入 %1：
%2

未写入任何内容；已有的同名文件保持不变。</translation>
    </message>
    <message>
        <source>Exported, with warnings</source>
        <translation>已导出，但有警告</translation>
    </message>
    <message>
        <source>%1 written (%2, %3 bytes). Before loading it, note:

- %4</source>
        <translation>已写入 %1（%2，%3 字节）。加载前请注意：

- %4</translation>
    </message>
</context>
</TS>
