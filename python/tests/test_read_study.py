"""shockfrac.read_study and read_calibration; to_si."""
import pytest

import shockfrac


def test_study_table(study_dir):
    table = shockfrac.read_study(study_dir)
    assert list(table["run"]) == [0, 1]
    assert list(table["status"]) == ["completed", "completed"]
    assert [shockfrac.to_si(v) for v in table["time.end"]] == pytest.approx([1e-6, 2e-6])
    assert "performance.wall_s" in table and (table["performance.wall_s"] > 0).all()
    # each row names its run folder, which read_run reads
    run = shockfrac.read_run(table["folder"][1])
    assert run.get("time.reached") == pytest.approx(2e-6)


def test_calibration_table(tmp_path):
    (tmp_path / "calibration.csv").write_text(
        "stage,s,alpha,location_x,residual\nscan,2.5,2e-06,,\nbisect,3,1e-05,0.0075,-1e-04\n")
    table = shockfrac.read_study(str(tmp_path))
    assert list(table["stage"]) == ["scan", "bisect"]
    assert table["location_x"].isna().tolist() == [True, False]
    assert shockfrac.read_calibration(str(tmp_path / "calibration.csv")).shape == (2, 5)


def test_missing_study(tmp_path):
    with pytest.raises(FileNotFoundError, match="no study.csv"):
        shockfrac.read_study(str(tmp_path))


def test_to_si():
    assert shockfrac.to_si("0.03 mm") == pytest.approx(3e-5)
    assert shockfrac.to_si("52 MPa") == pytest.approx(52e6)
    assert shockfrac.to_si(2) == 2.0
    with pytest.raises(ValueError, match="furlong"):
        shockfrac.to_si("3 furlong")


def test_ensemble_rows_have_no_folder(tmp_path):
    # an ensemble (a study over seeds) ends with mean and std rows, which name no run folder
    (tmp_path / "study.csv").write_text(
        "run,status,solid.damage.sigma_star.seed,fracture.location_x\n"
        "0,completed,1,0.0068\n1,completed,2,0.0066\nmean,,,0.0067\nstd,,,0.00014\n")
    table = shockfrac.read_study(str(tmp_path))
    assert list(table["run"]) == ["0", "1", "mean", "std"]
    assert table["folder"][0].endswith("runs/000") and table["folder"][2] == ""
    assert table["fracture.location_x"].tolist() == pytest.approx([0.0068, 0.0066, 0.0067, 0.00014])
