"""``padlab validate traj.csv``: a trajectory file is recognised and checked (issue #14)."""

from __future__ import annotations

from experiment.cli import main


def test_a_good_trajectory_validates(tmp_path, capsys):
    path = tmp_path / "traj.csv"
    path.write_text("time,x,y,z,buttons\n0,0,0,0,0\n1.5,0.5,-0.2,0,1\n")
    assert main(["validate", str(path)]) == 0
    assert capsys.readouterr().out.strip() == f"{path}: ok (trajectory)"


def test_a_bad_cell_is_reported_at_its_line_and_column(tmp_path, capsys):
    path = tmp_path / "traj.csv"
    path.write_text("time,x,y,z\n0,0,0,0\n1,1.5,0,0\n")
    assert main(["validate", str(path)]) == 2
    assert f"{path}:3:3: x: expected a number in [-1, 1], found '1.5'" in capsys.readouterr().err


def test_a_csv_without_trajectory_columns_is_still_unknown(tmp_path, capsys):
    path = tmp_path / "other.csv"
    path.write_text("a,b\n1,2\n")
    assert main(["validate", str(path)]) == 2
    assert "cannot tell what kind of file this is" in capsys.readouterr().err
