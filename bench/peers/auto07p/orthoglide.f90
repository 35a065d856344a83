!----------------------------------------------------------------------
! orthoglide.f90: a z-slice of the boundary system of the Orthoglide
! (mechanisms/orthoglide.cpp) written as an AUTO-07p algebraic problem
! (IPS=0), for the AUTO peer of Frontier's benchmarks (issue 6).
!
! Legs of length l = 1 join the end-effector P = (x, y, z) to prismatic
! joints rho_i = 1 + sin v_i on the coordinate axes:
!   RW_i = (u_i - rho_i)^2 + sum_{j /= i} u_j^2 - l^2,      u = (x, y, z)
! R_v is diagonal, dRW_i/dv_i = -2 (u_i - rho_i) cos v_i, so the boundary
! system RW = 0, (R_v)^T xi = 0, xi.xi - 1 = 0 reads
!   RW_i = 0                                   (3)
!   -2 (u_i - rho_i) cos v_i xi_i = 0          (3)
!   xi1^2 + xi2^2 + xi3^2 - 1 = 0              (1)
! and the slice adds z - c = 0, c = PAR(10).  Unknowns
! X = (x, y, z, v1, v2, v3, xi1, xi2, xi3), 8 equations: curves.  As in
! rrr.f90, PAR(1) = x is AUTO's continuation parameter and the state is
! U = (y, z, v1, v2, v3, xi1, xi2, xi3); PVLS copies U into the monitors
! PAR(2..9) (UZSTOP watches v = PAR(4..6)) and dumps every point at full
! precision to fort.71.  Analytic Jacobian (JAC=1).
!
! The start (STPNT, from c in the environment variable ORTHOGLIDE_Z), c > 0: on the cylinder of leg 1,
! leg 1 orthogonal to its axis, xi = e1:
!   y = sqrt(1 - c^2), z = c, x = rho1 = m/2 with m = min(c, sqrt(1 - c^2)),
!   rho2 = y + sqrt(1 - x^2 - c^2)   (leg 2 closes: x^2 + (y-rho2)^2 + c^2 = 1)
!   rho3 = c + sqrt(c^2 - x^2)       (leg 3 closes: x^2 + y^2 + (c-rho3)^2 = 1)
! x <= m makes both roots real; rho2, rho3 lie in (0, 2) and legs 2 and 3
! are not orthogonal (the square roots are > 0), so only leg 1 is singular
! and xi = e1 is its normal: a regular point.  For c = 0 that point is the
! corner (0, 1, 0) with every joint at a limit, and no regular start
! exists: on z = 0 every solution of the slice system is singular (see
! README.md); the start is then (0.8, 0.6, 0) with rho1 = rho3 = 0 (legs 1
! and 3 at their limits), rho2 = 1.2, xi = e1.
!----------------------------------------------------------------------

MODULE orthoglide_model
  IMPLICIT NONE
  DOUBLE PRECISION, PARAMETER :: LEG = 1.0D0
CONTAINS
  ! The slice residual F(8) and, if WANTJ, its 8x9 Jacobian with respect to X.
  SUBROUTINE boundary(X, c, F, J, WANTJ)
    DOUBLE PRECISION, INTENT(IN) :: X(9), c
    DOUBLE PRECISION, INTENT(OUT) :: F(8), J(8,9)
    LOGICAL, INTENT(IN) :: WANTJ
    DOUBLE PRECISION :: u(3), v(3), xi(3), rho(3), d(3), cv(3), sv(3)
    INTEGER :: i, k
    u = X(1:3)
    v = X(4:6)
    xi = X(7:9)
    sv = SIN(v)
    cv = COS(v)
    rho = 1.0D0 + sv
    d = u - rho
    DO i = 1, 3
      F(i) = d(i)**2 - u(i)**2 + SUM(u**2) - LEG**2
      F(3+i) = -2.0D0 * d(i) * cv(i) * xi(i)
    END DO
    F(7) = SUM(xi**2) - 1.0D0
    F(8) = u(3) - c
    IF (.NOT. WANTJ) RETURN
    J = 0.0D0
    DO i = 1, 3
      DO k = 1, 3
        J(i,k) = 2.0D0 * u(k)
      END DO
      J(i,i) = 2.0D0 * d(i)
      J(i,3+i) = -2.0D0 * d(i) * cv(i)
      ! F(3+i) = -2 d_i cos v_i xi_i, d_i = u_i - 1 - sin v_i
      J(3+i,i) = -2.0D0 * cv(i) * xi(i)
      J(3+i,3+i) = 2.0D0 * cv(i)**2 * xi(i) + 2.0D0 * d(i) * sv(i) * xi(i)
      J(3+i,6+i) = -2.0D0 * d(i) * cv(i)
      J(7,6+i) = 2.0D0 * xi(i)
    END DO
    J(8,3) = 1.0D0
  END SUBROUTINE boundary

  ! The start point of the slice z = c (see the header).
  SUBROUTINE start_point(c, X)
    DOUBLE PRECISION, INTENT(IN) :: c
    DOUBLE PRECISION, INTENT(OUT) :: X(9)
    DOUBLE PRECISION :: y, m, rho(3)
    IF (c > 0.0D0) THEN
      y = SQRT(1.0D0 - c**2)
      m = MIN(c, y)
      X(1) = 0.5D0 * m
      X(2) = y
      rho(1) = X(1)
      rho(2) = y + SQRT(1.0D0 - X(1)**2 - c**2)
      rho(3) = c + SQRT(c**2 - X(1)**2)
    ELSE
      X(1) = 0.8D0
      X(2) = 0.6D0
      rho = (/ 0.0D0, 1.2D0, 0.0D0 /)
    END IF
    X(3) = c
    X(4:6) = ASIN(rho - 1.0D0)
    X(7:9) = (/ 1.0D0, 0.0D0, 0.0D0 /)
  END SUBROUTINE start_point
END MODULE orthoglide_model

SUBROUTINE FUNC(NDIM, U, ICP, PAR, IJAC, F, DFDU, DFDP)
  USE orthoglide_model
  IMPLICIT NONE
  INTEGER, INTENT(IN) :: NDIM, ICP(*), IJAC
  DOUBLE PRECISION, INTENT(IN) :: U(NDIM), PAR(*)
  DOUBLE PRECISION, INTENT(OUT) :: F(NDIM)
  DOUBLE PRECISION, INTENT(INOUT) :: DFDU(NDIM,NDIM), DFDP(NDIM,*)
  DOUBLE PRECISION :: X(9), J(8,9)
  X(1) = PAR(1)
  X(2:9) = U(1:8)
  CALL boundary(X, PAR(10), F, J, IJAC /= 0)
  IF (IJAC == 0) RETURN
  DFDU(1:8,1:8) = J(:,2:9)
  IF (IJAC == 1) RETURN
  ! Only PAR(1) (and the fixed level PAR(10)) enter the equations; PAR(2..9) are monitors.
  DFDP(1:8,1:10) = 0.0D0
  DFDP(1:8,1) = J(:,1)
  DFDP(8,10) = -1.0D0
END SUBROUTINE FUNC

SUBROUTINE STPNT(NDIM, U, PAR, T)
  USE orthoglide_model
  IMPLICIT NONE
  INTEGER, INTENT(IN) :: NDIM
  DOUBLE PRECISION, INTENT(INOUT) :: U(NDIM), PAR(*)
  DOUBLE PRECISION, INTENT(IN) :: T
  DOUBLE PRECISION :: X(9), c
  CHARACTER(LEN=64) :: text
  INTEGER :: status
  ! AUTO applies the constant PAR (which sets PAR(10) = c for every run) only after STPNT, so the level
  ! comes to STPNT through the environment (driver.py sets ORTHOGLIDE_Z to the same value).
  CALL GET_ENVIRONMENT_VARIABLE('ORTHOGLIDE_Z', text, STATUS=status)
  IF (status /= 0) STOP 'orthoglide.f90: STPNT needs the level z = c in ORTHOGLIDE_Z'
  READ(text, *) c
  CALL start_point(c, X)
  PAR(10) = c
  PAR(1) = X(1)
  U(1:8) = X(2:9)
  PAR(2:9) = U(1:8)
END SUBROUTINE STPNT

SUBROUTINE PVLS(NDIM, U, PAR)
  IMPLICIT NONE
  INTEGER, INTENT(IN) :: NDIM
  DOUBLE PRECISION, INTENT(IN) :: U(NDIM)
  DOUBLE PRECISION, INTENT(INOUT) :: PAR(*)
  LOGICAL, SAVE :: opened = .FALSE.
  PAR(2:9) = U(1:8)
  IF (.NOT. opened) THEN
    OPEN(UNIT=71, FILE='fort.71', STATUS='REPLACE', ACTION='WRITE')
    opened = .TRUE.
  END IF
  WRITE(71, '(9ES25.16E3)') PAR(1), U(1:8)
END SUBROUTINE PVLS

SUBROUTINE BCND
END SUBROUTINE BCND

SUBROUTINE ICND
END SUBROUTINE ICND

SUBROUTINE FOPT
END SUBROUTINE FOPT
