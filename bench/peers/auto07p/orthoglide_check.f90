!----------------------------------------------------------------------
! orthoglide_check.f90: checks the analytic Jacobian of orthoglide.f90
! (JAC=1) against central differences at 200 pseudo-random points, and that
! the start point of every level given on the command line solves the slice
! system (|R|_inf at rounding level, 1e-15).  Built and run by ./run
! --problem orthoglide before the benchmark.  Exits with status 1 on
! failure.  Prints, per level, the start point at full precision.
!----------------------------------------------------------------------
PROGRAM orthoglide_check
  USE orthoglide_model
  IMPLICIT NONE
  DOUBLE PRECISION :: X(9), F(8), J(8,9), Fp(8), Fm(8), unused(8,9), h, err, start, c, worst_start
  INTEGER :: k, trial, n, arg
  CHARACTER(LEN=64) :: text
  INTEGER, ALLOCATABLE :: seed(:)
  CALL RANDOM_SEED(SIZE=k)
  ALLOCATE(seed(k))
  seed = 12345
  CALL RANDOM_SEED(PUT=seed)
  err = 0.0D0
  h = 1.0D-6
  DO trial = 1, 200
    CALL RANDOM_NUMBER(X)
    X = 4.0D0 * X - 2.0D0
    CALL RANDOM_NUMBER(c)
    CALL boundary(X, c, F, J, .TRUE.)
    DO k = 1, 9
      X(k) = X(k) + h
      CALL boundary(X, c, Fp, unused, .FALSE.)
      X(k) = X(k) - 2.0D0 * h
      CALL boundary(X, c, Fm, unused, .FALSE.)
      X(k) = X(k) + h
      err = MAX(err, MAXVAL(ABS((Fp - Fm) / (2.0D0 * h) - J(:,k))))
    END DO
  END DO
  WRITE(*, '(A,ES10.3)') 'orthoglide_check: max |J - central differences| = ', err
  worst_start = 0.0D0
  n = COMMAND_ARGUMENT_COUNT()
  DO arg = 1, n
    CALL GET_COMMAND_ARGUMENT(arg, text)
    READ(text, *) c
    CALL start_point(c, X)
    CALL boundary(X, c, F, J, .FALSE.)
    start = MAXVAL(ABS(F))
    worst_start = MAX(worst_start, start)
    WRITE(*, '(A,F6.3,A,ES10.3,A,9ES24.16)') 'orthoglide_check: z = ', c, ', |R(start)|_inf = ', start, &
      ', start =', X
  END DO
  IF (err > 1.0D-6 .OR. worst_start > 1.0D-15) STOP 1
END PROGRAM orthoglide_check
