// Live sources (issue 23): what a typed source is, why one cannot be opened (one line
// naming it), a video's frames exactly as OpenCV decodes them and a kept frame
// segmenting the same again, the recorder's files, and a watched folder that never
// reads half a file.
#include <fstream>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include "ctab/image_io.h"
#include "ctab/live/folder_watch.h"
#include "ctab/live/frame_recorder.h"
#include "ctab/live/network_probe.h"
#include "ctab/live/source_spec.h"
#include "ctab/live/video_reader.h"
#include "live_test_support.h"
#include "test_support.h"

namespace ctab::test {
namespace {

using namespace std::chrono_literals;

// A local port that nothing listens on: bound, then closed.
int closedPort() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address);
  socklen_t length = sizeof address;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length);
  ::close(fd);
  return ntohs(address.sin_port);
}

std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

void writeAll(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));
}

TEST(SourceSpec, TheTypedTextSaysWhatTheSourceIs) {
  ScratchDir dir;
  EXPECT_EQ(classifySource("http://10.0.0.5:8080/stream.mjpg").kind, SourceKind::Url);
  EXPECT_EQ(classifySource("rtsp://cam/live").kind, SourceKind::Url);
  EXPECT_EQ(classifySource("/dev/video0").kind, SourceKind::Device);
  EXPECT_EQ(classifySource(dir.path().string()).kind, SourceKind::Folder);
  EXPECT_EQ(classifySource("match.mp4").kind, SourceKind::File);
  const SourceSpec file = classifySource("file:///tmp/x.avi");
  EXPECT_EQ(file.kind, SourceKind::File);
  EXPECT_EQ(file.location, "/tmp/x.avi");
  EXPECT_TRUE(isLossyCodec("MJPG"));
  EXPECT_TRUE(isLossyCodec("h264"));
  EXPECT_TRUE(isLossyCodec("mjpe"));
  EXPECT_FALSE(isLossyCodec("YUYV"));
  EXPECT_FALSE(isLossyCodec("FFV1"));
  EXPECT_FALSE(isLossyCodec("png "));
}

TEST(NetworkProbe, UrlsAreTakenApartWithTheSchemesPorts) {
  auto u = parseUrl("http://user@robot.local:8080/cam?x=1");
  ASSERT_TRUE(u);
  EXPECT_EQ(u->host, "robot.local");
  EXPECT_EQ(u->port, 8080);
  EXPECT_EQ(parseUrl("rtsp://10.1.1.2/live")->port, 554);
  EXPECT_EQ(parseUrl("http://[::1]:81/")->host, "::1");
  EXPECT_FALSE(parseUrl("http://:80/"));
  EXPECT_FALSE(parseUrl("http://host:99999/"));
}

TEST(VideoSource, EachSourceThatCannotOpenSaysWhichAndWhy) {
  ScratchDir dir;
  auto message = [](const SourceSpec& spec) {
    auto r = openVideoSource(spec);
    return r ? std::string("opened") : r.error().message;
  };
  const std::string missing = dir.file("none.avi");
  EXPECT_EQ(message(classifySource(missing)), missing + ": no such file");
  writeAll(dir.file("empty.avi"), "");
  EXPECT_EQ(message(classifySource(dir.file("empty.avi"))), dir.file("empty.avi") + ": file is empty");
  writeAll(dir.file("notes.avi"), "these are not frames\n");
  EXPECT_EQ(message(classifySource(dir.file("notes.avi"))),
            dir.file("notes.avi") + ": not a video that OpenCV's FFmpeg back-end can read");
  const std::string camera = message(classifySource("/dev/video97"));
  EXPECT_EQ(camera.rfind("/dev/video97: no such camera (", 0), 0u) << camera;
  const std::string refused = "http://127.0.0.1:" + std::to_string(closedPort()) + "/stream";
  const std::string said = message(classifySource(refused));
  EXPECT_EQ(said.rfind(refused + ": connection refused at 127.0.0.1:", 0), 0u) << said;
  const std::string unknown = message(classifySource("http://no-such-host.invalid/stream"));
  EXPECT_NE(unknown.find("cannot find the host 'no-such-host.invalid'"), std::string::npos) << unknown;
  for (const std::string& m : {camera, said, unknown}) EXPECT_EQ(m.find('\n'), std::string::npos);
}

// Issue 29, item 9: a server that takes the connection and then sends nothing is said
// as that, not as one that "answered but sent no video".
TEST(VideoSource, AStalledServerIsSaidAsSendingNothing) {
  const int listener = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ASSERT_EQ(::bind(listener, reinterpret_cast<sockaddr*>(&address), sizeof address), 0);
  ASSERT_EQ(::listen(listener, 4), 0);  // the kernel accepts; nobody ever answers
  socklen_t length = sizeof address;
  ::getsockname(listener, reinterpret_cast<sockaddr*>(&address), &length);
  const std::string url = "http://127.0.0.1:" + std::to_string(ntohs(address.sin_port)) + "/stream";
  auto opened = openVideoSource(classifySource(url));
  ::close(listener);
  ASSERT_FALSE(opened.ok());
  EXPECT_EQ(opened.error().message,
            url + ": connected, but no frame came in 5 s (the server sends nothing)");
}

TEST(SourceSpec, CodecsAreNamedAsUsersKnowThem) {
  EXPECT_EQ(codecName("mjpe"), "MJPEG");  // what OpenCV says of an HTTP MJPEG stream
  EXPECT_EQ(codecName("MJPG"), "MJPEG");
  EXPECT_EQ(codecName("avc1"), "H.264");
  EXPECT_EQ(codecName("hev1"), "H.265");
  EXPECT_EQ(codecName("FMP4"), "MPEG-4");
  EXPECT_EQ(codecName(""), "raw");
  EXPECT_EQ(codecName("abcd"), "ABCD");
}

TEST(VideoSource, FramesAreWhatOpenCvDecodesAndAKeptFrameReadsTheSame) {
  ScratchDir dir;
  const std::string video = dir.file("clip.avi");
  ASSERT_TRUE(writeSampleVideo(video, 3, 10));
  auto reader = openVideoSource(classifySource(video));
  ASSERT_TRUE(reader) << reader.error().message;
  const SourceInfo& info = reader.value()->info();
  EXPECT_EQ(info.codec, "MJPG");
  EXPECT_TRUE(info.lossy);
  EXPECT_TRUE(info.paced);
  EXPECT_EQ(info.width, 320);
  EXPECT_DOUBLE_EQ(info.fps, 10);
  cv::VideoCapture direct(video, cv::CAP_FFMPEG);
  for (int i = 0; i < 3; ++i) {
    CapturedFrame frame;
    ASSERT_EQ(reader.value()->read(frame).outcome, ReadOutcome::Frame);
    cv::Mat decoded;
    ASSERT_TRUE(direct.read(decoded));
    ASSERT_EQ(frame.width, decoded.cols);
    // The colours as decoded, and their YCbCr by the spec's equations, pixel by pixel.
    for (int y = 0; y < decoded.rows; y += 7)
      for (int x = 0; x < decoded.cols; x += 5) {
        const cv::Vec3b bgr = decoded.at<cv::Vec3b>(y, x);
        const std::size_t at = (std::size_t(y) * frame.width + x) * 3;
        const auto rgb = frame.rgbAt(x, y);
        ASSERT_EQ(rgb[0], bgr[2]);
        ASSERT_EQ(rgb[1], bgr[1]);
        ASSERT_EQ(rgb[2], bgr[0]);
        std::uint8_t want[3];
        rgbToYcbcr(bgr[2], bgr[1], bgr[0], want);
        ASSERT_EQ(frame.ycbcr[at + 1], want[1]);
        ASSERT_EQ(frame.ycbcr[at + 2], want[2]);
      }
    // Kept as a file and opened again: the very same YCbCr, so the same blobs.
    const std::string kept = dir.file("kept" + std::to_string(i) + ".png");
    ASSERT_TRUE(writeCapturedFrame(kept, frame));
    auto loaded = loadImageFile(kept);
    ASSERT_TRUE(loaded);
    EXPECT_EQ(loaded->bytes, frame.ycbcr);
  }
  CapturedFrame end;
  const ReadResult r = reader.value()->read(end);
  EXPECT_EQ(r.outcome, ReadOutcome::End);
  EXPECT_EQ(r.why, video + ": ended after 3 frames");
  EXPECT_TRUE(reader.value()->rewind());
  EXPECT_EQ(reader.value()->read(end).outcome, ReadOutcome::Frame);
}

TEST(FrameRecorder, WritesEveryFrameLosslesslyAndNeverOverAnEarlierRecording) {
  ScratchDir dir;
  std::vector<FramePtr> frames;
  for (const cv::Mat& m : sampleFrames(4))
    frames.push_back(std::make_shared<const CapturedFrame>(
        captureFromPixels(m.data, m.cols, m.rows, int(m.step), 3, ChannelOrder::Bgr)));
  const std::string folder = dir.file("rec");
  {
    FrameRecorder recorder(folder, "take");
    for (const FramePtr& f : frames) recorder.add(f);
    const FrameRecorder::Report report = recorder.finish();
    EXPECT_EQ(report.written, 4u);
    EXPECT_EQ(report.dropped, 0u);
  }
  for (int i = 0; i < 4; ++i) {
    auto loaded = loadImageFile(folder + "/take_00000" + std::to_string(i + 1) + ".png");
    ASSERT_TRUE(loaded);
    EXPECT_EQ(loaded->bytes, frames[std::size_t(i)]->ycbcr);
  }
  FrameRecorder second(folder, "take");
  second.add(frames[0]);
  EXPECT_EQ(second.finish().written, 1u);
  EXPECT_TRUE(fs::exists(folder + "/take_000005.png"));
  // A budget smaller than two frames: the second waits in none, and is counted.
  FrameRecorder tight(dir.file("tight"), "t", frames[0]->bytes() + 10);
  for (int i = 0; i < 200; ++i) tight.add(frames[0]);
  const auto report = tight.finish();
  EXPECT_EQ(report.written + report.dropped, 200u);
}

TEST(FolderWatch, AFileWrittenInPiecesIsReadOnceWhole) {
  ScratchDir dir;
  const std::string png = readAll(std::string(CTAB_SOURCE_DIR) + "/sample_images/scene_001.png");
  FolderWatch watch(dir.path().string(), [](const std::string& name) {
    return name.size() > 4 && name.substr(name.size() - 4) == ".png";
  });
  auto t = FolderWatch::Clock::now();
  auto poll = [&] {
    t += 250ms;
    auto r = watch.poll(t);
    EXPECT_TRUE(r);
    return r ? r.value() : std::vector<std::string>{};
  };
  EXPECT_TRUE(poll().empty());
  const std::string slow = dir.file("b_slow.png");
  // Pieces, with polls between them and after the last piece but one: never ready.
  for (std::size_t cut : {png.size() / 4, png.size() / 2, png.size() - 20}) {
    writeAll(slow, png.substr(0, cut));
    EXPECT_TRUE(poll().empty());
    EXPECT_TRUE(poll().empty());  // stable for a while, but not whole
  }
  writeAll(dir.file("a_fast.png"), png);  // whole at once (as if renamed into place)
  writeAll(dir.file(".hidden.png"), png);
  writeAll(dir.file("c.png.part"), png);
  EXPECT_TRUE(poll().empty());  // seen once: not yet stable
  EXPECT_EQ(poll(), std::vector<std::string>{dir.file("a_fast.png")});
  writeAll(slow, png);
  EXPECT_TRUE(poll().empty());
  EXPECT_EQ(poll(), std::vector<std::string>{slow});
  EXPECT_TRUE(poll().empty());  // each file once
  EXPECT_EQ(watch.waiting(), 0u);
  // A file that never becomes whole is handed over in the end, for its reader to report.
  writeAll(dir.file("d_cut.png"), png.substr(0, 100));
  for (int i = 0; i < 20; ++i) {
    const auto ready = poll();
    if (!ready.empty()) {
      EXPECT_EQ(ready, std::vector<std::string>{dir.file("d_cut.png")});
      EXPECT_GE(i, 19);  // after five seconds of polls
    }
  }
  fs::remove_all(dir.path() / "gone");
  FolderWatch gone((dir.path() / "gone").string(), [](const std::string&) { return true; });
  auto r = gone.poll();
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().message.rfind((dir.path() / "gone").string() + ": cannot be watched", 0), 0u);
}

TEST(FolderWatch, FormatsSayWhenAFileIsWhole) {
  ScratchDir dir;
  const std::string png = readAll(std::string(CTAB_SOURCE_DIR) + "/sample_images/scene_001.png");
  writeAll(dir.file("whole.png"), png);
  writeAll(dir.file("cut.png"), png.substr(0, png.size() - 1));
  EXPECT_TRUE(frameFileLooksWhole(dir.file("whole.png")));
  EXPECT_FALSE(frameFileLooksWhole(dir.file("cut.png")));
  std::vector<std::uint8_t> jpeg;
  cv::imencode(".jpg", sampleFrames(1)[0], jpeg);
  const std::string jpg(jpeg.begin(), jpeg.end());
  writeAll(dir.file("whole.jpg"), jpg);
  writeAll(dir.file("padded.jpg"), jpg + std::string(8, '\0'));
  writeAll(dir.file("cut.jpg"), jpg.substr(0, jpg.size() / 2));
  EXPECT_TRUE(frameFileLooksWhole(dir.file("whole.jpg")));
  EXPECT_TRUE(frameFileLooksWhole(dir.file("padded.jpg")));
  EXPECT_FALSE(frameFileLooksWhole(dir.file("cut.jpg")));
}

}  // namespace
}  // namespace ctab::test
