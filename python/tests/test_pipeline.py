"""The Python module against the command line: the same inputs and seeds give the same files."""
import csv
import io
import re
import wave

import numpy as np
import pytest

import diffloc

# The paper's hidden clap through the onset front end, cut to 3 s so that the audio paths run in
# seconds: the built-in's resolved YAML, as `diffloc simulate` writes it, with its duration changed.
SHORT_ONSET_SCENE = re.sub(r"(?m)^duration_s: .*$", "duration_s: 3",
                           diffloc.Scenario.builtin("static-clap-nlos-onset").to_yaml())
assert "duration_s: 3\n" in SHORT_ONSET_SCENE


@pytest.fixture(scope="module")
def geometric_run(cli, tmp_path_factory):
    out = tmp_path_factory.mktemp("static-clap-nlos")
    cli("simulate", "static-clap-nlos", "--out", out)
    return out


def estimates_rows(text):
    """estimates.csv's rows without the two timing columns (trace_ms, filter_ms: measured)."""
    rows = list(csv.reader(io.StringIO(text)))
    timing = {rows[0].index("trace_ms"), rows[0].index("filter_ms")}
    return [[v for i, v in enumerate(row) if i not in timing] for row in rows]


def test_simulate_writes_what_the_command_line_writes(geometric_run):
    sim = diffloc.Scenario.builtin("static-clap-nlos").simulate()
    assert sim.observations.to_odas_json() == (geometric_run / "observations.json").read_text()
    assert sim.truth.to_csv() == (geometric_run / "truth.csv").read_text()
    poses = diffloc.read_tum(str(geometric_run / "poses.txt"))
    np.testing.assert_allclose(sim.poses, poses, atol=1e-6)
    assert sim.audio is None and sim.fs is None
    assert sim.mics.shape == (3, 8)


def test_localize_gives_the_command_lines_estimates(cli, geometric_run, tmp_path):
    out = tmp_path / "estimates.csv"
    cli("localize", "--mesh", geometric_run / "localizer_mesh.ply",
        "--observations", geometric_run / "observations.json",
        "--poses", geometric_run / "poses.txt", "--seed", 3, "--nd", 2, "--out", out)
    poses = diffloc.read_tum(str(geometric_run / "poses.txt"))
    mesh = diffloc.Mesh.load(str(geometric_run / "localizer_mesh.ply"), interior=poses[0, 1:4])
    observations = diffloc.Observations.from_odas_json(
        (geometric_run / "observations.json").read_text())
    estimates = diffloc.Localizer(mesh, seed=3, N_d=2).run(observations, poses)
    assert estimates_rows(estimates.to_csv()) == estimates_rows(out.read_text())
    # The columns say the same as the file, and the score is the command line's.
    columns = estimates.columns()
    assert len(estimates) == len(columns["t"]) == len(out.read_text().splitlines()) - 1
    assert np.all(np.isnan(columns["x"][~columns["converged"]]))
    assert np.all(columns["source"] == 0)  # one track: every row source 0
    truth = diffloc.Truth.from_csv(str(geometric_run / "truth.csv"))
    assert np.all(truth.columns()["source"] == 0)
    score = diffloc.score(estimates, truth)
    report = cli("score", "--estimates", out, "--truth", geometric_run / "truth.csv").stdout
    assert f"{score['cutoff_error_m']:.3f}" in report
    assert 0 < score["cutoff_error_m"] < 2.0


def test_doa_hears_what_the_command_line_hears(cli, tmp_path):
    scene = tmp_path / "short-onset.yaml"
    scene.write_text(SHORT_ONSET_SCENE)
    out = tmp_path / "sim"
    cli("simulate", scene, "--out", out)
    sim = diffloc.Scenario.from_yaml(str(scene)).simulate()
    assert sim.observations.to_odas_json() == (out / "observations.json").read_text()
    assert sim.audio.dtype == np.float32 and sim.audio.shape == (8, 3 * 16000)
    assert sim.fs == 16000
    for onset in (False, True):
        flags = ["--onset"] if onset else []
        heard = cli("doa", "--audio", out / "audio.wav", "--array", "cube", *flags).stdout
        assert diffloc.doa(sim.audio, sim.fs, sim.mics, onset=onset).to_odas_json() == heard
        assert diffloc.doa(sim.audio, sim.fs, "cube", onset=onset).to_odas_json() == heard
    # float64 audio is heard the same as the float32 it holds.
    assert (diffloc.doa(sim.audio.astype(np.float64), sim.fs, "cube").to_odas_json() ==
            diffloc.doa(sim.audio, sim.fs, "cube").to_odas_json())
    # The front end's settings, as a scenario's `frontend:` section or `doa --set` gives them.
    banded = cli("doa", "--audio", out / "audio.wav", "--array", "cube",
                 "--set", "srp.min_frequency_hz=300", "--set", "srp.grid_level=3").stdout
    settings = {"srp": {"min_frequency_hz": 300, "grid_level": 3}}
    assert diffloc.doa(sim.audio, sim.fs, "cube", settings=settings).to_odas_json() == banded
    text = "frontend:\n  srp:\n    min_frequency_hz: 300\n    grid_level: 3\n"
    assert diffloc.doa(sim.audio, sim.fs, "cube", settings=text).to_odas_json() == banded
    assert banded != diffloc.doa(sim.audio, sim.fs, "cube").to_odas_json()
    with pytest.raises(ValueError, match="frontend.srp.bogus"):
        diffloc.doa(sim.audio, sim.fs, "cube", settings={"srp": {"bogus": 1}})
    columns = sim.observations.columns()
    assert np.any(~np.isnan(columns["delay_ms"]))  # the onsets' arrivals carry their delays


def write_wav(path, audio, fs):
    """16-bit PCM, one channel per row of `audio` (Python's own wave module)."""
    pcm = np.clip(audio.T * 32767, -32768, 32767).astype("<i2")
    with wave.open(str(path), "wb") as f:
        f.setnchannels(audio.shape[0])
        f.setsampwidth(2)
        f.setframerate(fs)
        f.writeframes(pcm.tobytes())


def test_a_recording_with_another_channel_count_is_refused_as_the_command_line_refuses_it(
        cli, tmp_path):
    rng = np.random.default_rng(1)
    audio = rng.normal(0, 0.1, (6, 16000)).astype(np.float32)
    path = tmp_path / "six.wav"
    write_wav(path, audio, 16000)
    result = cli("doa", "--audio", path, "--array", "cube", check=False)
    assert result.returncode == 2
    cli_message = result.stderr.strip().split(f"{path}: ", 1)[1]
    with pytest.raises(ValueError) as error:
        diffloc.doa(audio, 16000, "cube")
    assert str(error.value) == "audio: " + cli_message
    with pytest.raises(ValueError, match="pass audio.T"):
        diffloc.doa(rng.normal(0, 0.1, (16000, 8)), 16000, "cube")
    with pytest.raises(ValueError, match="sample rate"):
        diffloc.doa(rng.normal(0, 0.1, (8, 16000)), 100, "cube")
    with pytest.raises(ValueError, match="silent"):
        diffloc.doa(np.zeros((8, 16000)), 16000, "cube")


def test_bad_input_is_a_value_error_with_the_key():
    with pytest.raises(ValueError, match="no-such-scene"):
        diffloc.Scenario.builtin("no-such-scene")
    with pytest.raises(ValueError, match=r"<text>:2: duration_s"):
        diffloc.Scenario.from_yaml("name: x\nduration_s: -3\n")
    mesh = diffloc.Scenario.builtin("static-clap-nlos").true_mesh()
    with pytest.raises(ValueError, match="sigma_theta_deg"):
        diffloc.Localizer(mesh, sigma_theta_deg=-1)
    with pytest.raises(ValueError, match="no_such_key"):
        diffloc.Localizer(mesh, no_such_key=1)
    with pytest.raises(ValueError, match="preset"):
        diffloc.Localizer(mesh, preset="fastest")
    with pytest.raises(ValueError, match="observations:1"):
        diffloc.Observations.from_odas_json('{"timeStamp": 1, "src": [{"x": 1')
    localizer = diffloc.Localizer(mesh)
    with pytest.raises(ValueError, match="no ODAS frames"):
        diffloc.Observations.from_odas_json("")
    observations = diffloc.Observations.from_odas_json(
        '{"timeStamp": 0, "src": [{"x": 1, "y": 0, "z": 0, "E": 0.9}]}')
    with pytest.raises(ValueError, match="row 1: times must increase"):
        localizer.run(observations, np.array([[0, 1, 1, 1, 0, 0, 0, 1], [0, 1, 1, 1, 0, 0, 0, 1]]))
    with pytest.raises(ValueError, match="cutoff_m"):
        truth = diffloc.Truth([0.0, 0.1], [[2, 2, 1], [2, 2, 1]], [True, True])
        diffloc.score(localizer.run(observations, (1, 1, 1)), truth, cutoff_m=-1)
    with pytest.raises(ValueError, match="source: expected N × 3"):
        diffloc.Truth([0.0, 0.1], [[2, 2, 1]], [True, True])


def test_the_parameters_resolve_as_a_parameter_file_does():
    mesh = diffloc.Scenario.builtin("static-clap-nlos").true_mesh()
    text = diffloc.Localizer(mesh, preset="paper", N_d=7, likelihood="hybrid").params_yaml()
    assert "N_d: 7" in text and "likelihood: hybrid" in text
    assert diffloc.Localizer(mesh).params_yaml() != text


def test_two_sources_give_two_tracks_and_each_sources_score(cli, tmp_path):
    scene = diffloc.Scenario.builtin("static-clap-nlos-talker-los")
    sim = scene.simulate(seed=2)
    estimates = diffloc.Localizer(scene.localizer_mesh(), max_sources=2, seed=2).run(
        sim.observations, sim.poses)
    columns = estimates.columns()
    assert len(set(columns["source"][columns["converged"]])) >= 2  # a track per source
    score = diffloc.score(estimates, sim.truth)
    assert [p["active_windows"] > 0 for p in score["per_source"]] == [True, True]
    (tmp_path / "est.csv").write_text(estimates.to_csv())
    (tmp_path / "truth.csv").write_text(sim.truth.to_csv())
    report = cli("score", "--estimates", tmp_path / "est.csv",
                 "--truth", tmp_path / "truth.csv").stdout
    assert f"{score['cutoff_error_m']:.3f} m" in report
    for k, p in enumerate(score["per_source"]):
        assert f"source {k}:      {p['cutoff_error_m']:.3f} m" in report
        assert 0 <= p["assigned_windows"] <= p["active_windows"]


def test_a_builtin_is_its_scene_heard_through_its_front_end():
    names = diffloc.Scenario.builtin_names()
    assert names[:3] == ["static-clap-nlos", "static-clap-nlos-srp", "static-clap-nlos-onset"]
    srp = diffloc.Scenario.builtin("static-clap-nlos-srp")
    assert srp.frontend == "srp-phat"
    back = srp.hear_through("geometric")
    assert back.frontend == "geometric"
    geometric = diffloc.Scenario.builtin("static-clap-nlos")
    # Heard through geometric again, it is the scene itself but for its name and description.
    def keys(s):
        return [l for l in s.to_yaml().splitlines() if not l.startswith(("name:", "description:"))]

    assert keys(back) == keys(geometric)
    with pytest.raises(ValueError, match="not a front end"):
        srp.hear_through("music")
