"""figure() and video() write the bytes `kneewalk figure-data` + `figure-render` and `kneewalk video`
write; a build without the renderers has both, raising RuntimeError."""
import pytest

import kneewalk as kw

needs_renderers = pytest.mark.skipif(not kw.renderers, reason="built without the renderers")


@needs_renderers
def test_figure_is_figure_data_and_figure_render(cli, tmp_path):
    cli_dir, py_dir = tmp_path / "cli", tmp_path / "py"
    cli("figure-data", "fig10", "--ci", "-q", "-o", cli_dir / "data")
    cli("figure-render", "fig10", "--ci", "--data", cli_dir / "data", "-o", cli_dir / "fig10")
    written = kw.figure("fig10", str(py_dir), ci=True)
    assert written == [str(py_dir / f"fig10.{ext}") for ext in ("png", "pdf", "svg")]
    for name in ("data/fig10.csv", "data/fig10.csv.json", "fig10.png", "fig10.pdf", "fig10.svg"):
        assert (py_dir / name).read_bytes() == (cli_dir / name).read_bytes(), name
    with pytest.raises(ValueError, match=r"unknown figure .fig99.: no paper/specs/fig99\.toml"):
        kw.figure("fig99", str(py_dir))


@needs_renderers
def test_video_is_the_clis(cli, tmp_path):
    cli("video", "--seconds", "0.2", "--size", "160x120", "--am", "1.25", "--keep-data", tmp_path / "cli.csv",
        "-q", "-o", tmp_path / "cli.mp4")
    kw.video(str(tmp_path / "py.mp4"), seconds=0.2, size=(160, 120), reference={"Am": 1.25},
             keep_data=str(tmp_path / "py.csv"))
    assert (tmp_path / "py.mp4").read_bytes() == (tmp_path / "cli.mp4").read_bytes()
    assert (tmp_path / "py.csv").read_bytes() == (tmp_path / "cli.csv").read_bytes()
    with pytest.raises(ValueError, match="size: width 161 must be even"):
        kw.video(str(tmp_path / "x.mp4"), size=(161, 120))
    with pytest.raises(ValueError, match="the pendulum takes no steps"):
        kw.video(str(tmp_path / "x.mp4"), subject="pendulum", steps=2)


@pytest.mark.skipif(kw.renderers, reason="built with the renderers")
def test_without_renderers_both_raise(tmp_path):
    with pytest.raises(RuntimeError, match="without the renderers"):
        kw.figure("fig10", str(tmp_path))
    with pytest.raises(RuntimeError, match="without the renderers"):
        kw.video(str(tmp_path / "v.mp4"))
