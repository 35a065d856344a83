!----------------------------------------------------------------------
! jacobian_check.f90: checks the analytic Jacobian of rrr.f90 (JAC=1) against
! central differences at 200 pseudo-random points, and that the start point
! of STPNT solves the boundary system.  Built and run by ./run before the
! benchmark: AUTO would accept a wrong Jacobian silently and merely converge
! slowly or locate branch points badly, which would be charged to AUTO.
! Exits with status 1 if the largest difference exceeds 1e-6 or the start
! residual exceeds 1e-14.
!----------------------------------------------------------------------
PROGRAM jacobian_check
  USE rrr_model
  IMPLICIT NONE
  DOUBLE PRECISION :: X(7), F(6), J(6,7), Fp(6), Fm(6), unused(6,7), h, err, start
  INTEGER :: k, trial
  INTEGER, ALLOCATABLE :: seed(:)
  CALL RANDOM_SEED(SIZE=k)
  ALLOCATE(seed(k))
  seed = 12345  ! fixed: the check is the same every time
  CALL RANDOM_SEED(PUT=seed)
  err = 0.0D0
  h = 1.0D-6
  DO trial = 1, 200
    CALL RANDOM_NUMBER(X)
    X = 8.0D0 * X - 4.0D0
    CALL boundary(X, F, J, .TRUE.)
    DO k = 1, 7
      X(k) = X(k) + h
      CALL boundary(X, Fp, unused, .FALSE.)
      X(k) = X(k) - 2.0D0 * h
      CALL boundary(X, Fm, unused, .FALSE.)
      X(k) = X(k) + h
      err = MAX(err, MAXVAL(ABS((Fp - Fm) / (2.0D0 * h) - J(:,k))))
    END DO
  END DO
  X = (/ 7.0D0, 0.0D0, 0.0D0, 0.0D0, 0.0D0, 1.0D0, 0.0D0 /)
  CALL boundary(X, F, J, .FALSE.)
  start = MAXVAL(ABS(F))
  WRITE(*, '(A,ES10.3,A,ES10.3)') 'jacobian_check: max |J - central differences| = ', err, &
    ', |R(start)|_inf = ', start
  IF (err > 1.0D-6 .OR. start > 1.0D-14) STOP 1
END PROGRAM jacobian_check
